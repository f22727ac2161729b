include(GoogleTest)

# One test binary per module, mirroring core/.
function(cogform_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cogform_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    COGFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COGFORM_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes"
    COGFORM_TEST_GRID_CACHE="${CMAKE_BINARY_DIR}/test-grid-cache")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB constraint_tests core/constraints/*_test.cc)
cogform_test(constraints_test ${constraint_tests})
file(GLOB geometry_tests core/geometry/*_test.cc)
cogform_test(geometry_test ${geometry_tests})
file(GLOB fabrication_tests core/fabrication/*_test.cc)
cogform_test(fabrication_test ${fabrication_tests})
file(GLOB io_tests core/io/*_test.cc)
cogform_test(io_test ${io_tests})
file(GLOB kinematics_tests core/kinematics/*_test.cc)
cogform_test(kinematics_test ${kinematics_tests})
file(GLOB model_tests core/model/*_test.cc)
cogform_test(model_test ${model_tests})
file(GLOB solver_tests core/solver/*_test.cc core/session/*_test.cc)
cogform_test(solver_test ${solver_tests})
file(GLOB e2e_tests e2e/*_test.cc)
cogform_test(e2e_test ${e2e_tests})
target_compile_definitions(e2e_test PRIVATE COGFORM_CLI="$<TARGET_FILE:cogform>")
add_dependencies(e2e_test cogform)

# The editor's tests: the camera maths, and the real window under Xvfb driven by scripts and by
# X input events. Built only with the GUI.
if(COGFORM_HAVE_GUI)
  add_executable(gui_test gui/camera_test.cc gui/headers_free_of_third_party_test.cc gui/part_colors_test.cc gui/solver_worker_test.cc gui/status_text_test.cc gui/ui_layer_test.cc gui/gui_e2e_test.cc)
  target_link_libraries(gui_test PRIVATE cogform_gui GTest::gtest_main)
  target_include_directories(gui_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui/backends)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/gui_artefacts)
  target_compile_definitions(gui_test PRIVATE
    COGFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COGFORM_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes"
    COGFORM_GUI="$<TARGET_FILE:cogform-gui>"
    COGFORM_ARTEFACTS="${CMAKE_BINARY_DIR}/gui_artefacts")
  add_dependencies(gui_test cogform-gui)
  # The window tests share one display server each and the two cores: run them one at a time.
  gtest_discover_tests(gui_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The fuzz targets' entry points (tests/fuzz, issue 13), replayed over their seed corpus: the
# repository's own templates, edit scripts and meshes plus tests/fuzz/seeds/TARGET, and every
# input a fuzzing run found (tests/fuzz/regressions/TARGET). tools/fuzz.sh fuzzes them with clang.
set(fuzz_seeds_template ${PROJECT_SOURCE_DIR}/templates/*.json ${PROJECT_SOURCE_DIR}/tests/data/*.json)
set(fuzz_seeds_edit_script ${PROJECT_SOURCE_DIR}/templates/edits/*.json)
set(fuzz_seeds_design ${PROJECT_SOURCE_DIR}/templates/edits/*.json)
set(fuzz_seeds_mesh_obj ${PROJECT_SOURCE_DIR}/assets/*.obj ${PROJECT_SOURCE_DIR}/tests/data/*.obj)
set(fuzz_seeds_mesh_stl)
set(fuzz_seeds_mesh_ply)
set(fuzz_seeds_mesh_off)
set(fuzz_seeds_segmentation ${PROJECT_SOURCE_DIR}/templates/segmentations/*.json)
set(fuzz_seeds_session)
add_executable(fuzz_replay fuzz/fuzz_target.cc fuzz/replay_main.cc)
target_link_libraries(fuzz_replay PRIVATE cogform_core)
target_include_directories(fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fuzz_replay PRIVATE COGFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(target template edit_script design segmentation session mesh_obj mesh_stl mesh_ply mesh_off)
  file(GLOB inputs ${fuzz_seeds_${target}} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/${target}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target}/*)
  add_test(NAME FuzzReplay.${target} COMMAND fuzz_replay ${target} ${inputs})
endforeach()
