add_executable(cogform cogform_main.cc)
target_link_libraries(cogform PRIVATE cogform_core)

add_executable(cogform-make-assets make_assets.cc)
target_link_libraries(cogform-make-assets PRIVATE cogform_core OpenVDB::openvdb)
