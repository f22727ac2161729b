add_executable(cogform cogform_main.cc)
target_link_libraries(cogform PRIVATE cogform_core)

# The generator of assets/ is run by hand (README); no test runs it, so CI's sanitized build
# (COGFORM_SANITIZE) leaves it out.
if(NOT COGFORM_SANITIZE)
  add_executable(cogform-make-assets make_assets.cc)
  target_link_libraries(cogform-make-assets PRIVATE cogform_core OpenVDB::openvdb)
endif()
