// Everything an edit can change in a session, as plain data: what undo and redo restore and what
// a session file stores beside the template and shape references.
#pragma once

#include "geometry/shape_edit.h"
#include "model/design.h"
#include "model/mechanism_template.h"
#include "solver/mechanism_solver.h"

namespace cogform {

struct SessionState {
  Design design;
  std::vector<FixedScalar> fixed;  // parameters held in every solve
  FabricationParameters fabrication;         // d_O, d_gap, minimum teeth, module
  ShapeEdit shape_edit;            // relative to the shape as loaded
};

}  // namespace cogform
