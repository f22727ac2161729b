# cogform-gui: built when Dear ImGui (libimgui-dev), stb and GLFW are installed; core and the
# CLI never need them.
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(COGFORM_GUI_DEPS IMPORTED_TARGET imgui stb glfw3)
endif()
find_package(OpenGL COMPONENTS OpenGL)
if(NOT COGFORM_GUI_DEPS_FOUND OR NOT OpenGL_OpenGL_FOUND)
  message(STATUS "cogform-gui: not built (needs libimgui-dev, libstb-dev, libglfw3-dev, libgl-dev: tools/install-deps.sh --gui)")
  set(COGFORM_HAVE_GUI OFF PARENT_SCOPE)
  return()
endif()
set(COGFORM_HAVE_GUI ON PARENT_SCOPE)

add_library(cogform_gui STATIC camera.cc editor.cc gl_program.cc panels.cc part_colors.cc renderer.cc script_player.cc solver_worker.cc status_text.cc ui_layer.cc view_json.cc)
target_include_directories(cogform_gui PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE /usr/include/imgui/backends)
target_link_libraries(cogform_gui PUBLIC cogform_core PkgConfig::COGFORM_GUI_DEPS OpenGL::OpenGL Threads::Threads)
target_compile_options(cogform_gui PRIVATE -Wall -Wextra -Wno-unused-parameter)

add_executable(cogform-gui main.cc)
target_link_libraries(cogform-gui PRIVATE cogform_gui)
target_compile_definitions(cogform-gui PRIVATE COGFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
