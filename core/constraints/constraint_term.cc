#include "constraints/constraint_term.h"

namespace cogform {

const char* CategoryName(ConstraintCategory c) {
  switch (c) {
    case ConstraintCategory::kMechanical: return "mechanical";
    case ConstraintCategory::kFunctional: return "functional";
    case ConstraintCategory::kCollision: return "collision";
    case ConstraintCategory::kContainment: return "containment";
    case ConstraintCategory::kUser: return "user";
  }
  return "?";
}

}  // namespace cogform
