include(GoogleTest)

# One test binary per module, mirroring core/.
function(cogform_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cogform_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    COGFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COGFORM_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB constraint_tests core/constraints/*_test.cc)
cogform_test(constraints_test ${constraint_tests})
file(GLOB geometry_tests core/geometry/*_test.cc)
cogform_test(geometry_test ${geometry_tests})
file(GLOB io_tests core/io/*_test.cc)
cogform_test(io_test ${io_tests})
file(GLOB model_tests core/model/*_test.cc)
cogform_test(model_test ${model_tests})
file(GLOB solver_tests core/solver/*_test.cc core/session/*_test.cc)
cogform_test(solver_test ${solver_tests})
file(GLOB e2e_tests e2e/*_test.cc)
cogform_test(e2e_test ${e2e_tests})
target_compile_definitions(e2e_test PRIVATE COGFORM_CLI="$<TARGET_FILE:cogform>")
add_dependencies(e2e_test cogform)
