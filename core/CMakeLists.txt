# cogform_core: no OpenGL, no ImGui, no GLFW, ever (the GUI depends on core, never the reverse).
add_library(cogform_core STATIC
  constraints/constraint_term.cc
  constraints/expand_template.cc
  fabrication/assembly.cc
  fabrication/component_solid.cc
  fabrication/fab_check.cc
  fabrication/fab_export.cc
  fabrication/fab_grid.cc
  fabrication/fab_options.cc
  fabrication/fixation.cc
  fabrication/gear_profile.cc
  fabrication/mesh_topology.cc
  fabrication/motion_track.cc
  fabrication/part_plan.cc
  fabrication/polygon2d.cc
  fabrication/primitive.cc
  fabrication/render_parts.cc
  fabrication/shell.cc
  fabrication/surface_mask.cc
  fabrication/turn_clearance.cc
  fabrication/progress.cc
  fabrication/swept_cutaway.cc
  geometry/component_mesh.cc
  geometry/containment_check.cc
  geometry/display_mesh.cc
  geometry/exact_shape.cc
  geometry/mesh.cc
  geometry/mesh_check.cc
  geometry/part_containment.cc
  geometry/sdf_grid.cc
  geometry/shape_edit.cc
  geometry/shape_segmentation.cc
  geometry/surface_samples.cc
  geometry/target_shape.cc
  io/design_json.cc
  io/component_ref.cc
  kinematics/forward_simulation.cc
  io/design_reader.cc
  io/file_cache.cc
  io/edit_script.cc
  io/json_util.cc
  io/mesh_3mf.cc
  io/mesh_io.cc
  io/png_image.cc
  io/template_json.cc
  model/component_kind.cc
  model/connection_rules.cc
  model/design.cc
  model/mechanism_template.cc
  io/session_file.cc
  io/shape_edit_json.cc
  io/segmentation_json.cc
  io/simulation_json.cc
  session/edit_history.cc
  session/placement.cc
  session/session.cc
  session/session_fit.cc
  session/design_report.cc
  solver/mechanism_solver.cc
  solver/solver_options.cc
)
target_include_directories(cogform_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cogform_core
  PUBLIC Ceres::ceres Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE OpenVDB::openvdb embree TBB::tbb ZLIB::ZLIB lib3mf)
target_compile_options(cogform_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
