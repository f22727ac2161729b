// The editor's headers speak in cogform's own types (issue 14): JSON is written at the edge
// (gui/view_json.h) and Ceres stays behind the solver. Including them must bring in neither;
// this file fails to build when one does (it holds no test: the build is the check).
#include "gui/camera.h"
#include "gui/editor.h"
#include "gui/gl_program.h"
#include "gui/part_colors.h"
#include "gui/renderer.h"
#include "gui/script_player.h"
#include "gui/solver_worker.h"
#include "gui/ui_layer.h"
#include "gui/window_figures.h"

#ifdef NLOHMANN_JSON_VERSION_MAJOR
#error "nlohmann::json reaches the editor's headers"
#endif
#ifdef CERES_PUBLIC_PROBLEM_H_
#error "Ceres reaches the editor's headers"
#endif
