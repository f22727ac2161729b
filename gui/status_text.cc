#include "gui/status_text.h"

namespace cogform::gui {

std::string StatusText(const WorkerView& view) {
  std::string text = view.message;
  if (!view.rejected_by.empty()) text += " -- refused by: " + Describe(view.rejected_by, 3);
  if (view.is_paused) text = "[paused] " + text;
  // Until then the mechanism is kept inside by the loaded shape's field read through the edit.
  if (view.is_refining_shape) text += "  (building the edited shape's own distance field: a little more room may follow)";
  return text;
}

}  // namespace cogform::gui
