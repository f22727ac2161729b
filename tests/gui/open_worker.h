// Opening a template and a shape in the editor's worker, for the tests that drive it without a
// window: one place for what each of them would otherwise repeat.
#pragma once

#include <string>

#include "gui/solver_worker.h"

namespace cogform::gui {

inline std::string SourcePath(const std::string& p) { return std::string(COGFORM_SOURCE_DIR) + "/" + p; }

// Posts the open, waits for it, and returns the view (has_session false and a message on failure).
// voxels: the distance field's voxels along the shape's longest side (fewer for tests that build
// the fields of edited shapes).
inline WorkerView OpenAndWait(SolverWorker& worker, const std::string& template_file, const std::string& shape_file,
                              int voxels = SdfGridOptions{}.max_voxels_per_side) {
  Command open{Command::Kind::kOpen};
  open.template_path = SourcePath(template_file);
  open.shape_path = SourcePath(shape_file);
  open.options.shape.grid.max_voxels_per_side = voxels;
  worker.Post(open);
  worker.WaitIdle();
  return worker.View();
}

}  // namespace cogform::gui
