// Why an edit was refused (issue 13 item 7): a smallest set of what the edit asked, the parameters
// the user holds and the template's declarations (connections, functional specs, a component's
// own constraints) that cannot all hold, in the template's words. "Cannot all hold" is meant of
// the set alone: with every other declaration taken out the step is still refused, and without
// any one member the rest let it pass. Found in two steps: the holds and the declarations of the
// terms the refused step left violated, nearest the request first, are taken in growing prefixes
// until one alone refuses the step (grown along the template's connections when even all of them
// do not); then deletion filtering takes each member out in turn and keeps it out while the rest
// still refuse. Each test is the refused step made again by a solver built with only the set's
// declarations, on the parts they name; a part they read only by its sizes (a scale group's
// member that no joint of the set names) keeps its place and is in no collision pair.
#pragma once

#include <string>
#include <vector>

#include "geometry/sdf_grid.h"
#include "geometry/shape_segmentation.h"
#include "model/design.h"
#include "model/mechanism_template.h"
#include "solver/mechanism_solver.h"

namespace cogform {

// What the refused step asked: a drag of one component to a target, or scalars set.
struct ConflictRequest {
  int dragged = -1;  // the dragged component; -1 for a set
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  std::vector<FixedScalar> values;  // a set: the scalars asked for
  bool keep_fixed = false;          // a set: held from then on
};

struct ConflictExplanation {
  std::vector<ConflictMember> members;  // the request first
  bool minimal = false;  // every candidate was tested: without any one member the rest can be met
  int solves = 0;        // tests made
  double milliseconds = 0;
  // "A, B and C cannot all hold: remove one"; empty when no set was found.
  std::string Sentence() const;
};

struct ConflictInput {
  const MechanismTemplate* mechanism = nullptr;
  const Design* valid = nullptr;  // the state the refused step started from
  std::vector<FixedScalar> held;  // parameters the user holds (not the ones the set asks for)
  const SdfGrid* grid = nullptr;  // as the session's solver has them
  const ShapeSegmentation* segmentation = nullptr;
  SolverOptions options;
  std::vector<Violation> violated;  // what the refused step left violated
  double budget_ms = 250;           // past it the set found so far is given, marked not minimal
};

ConflictExplanation ExplainConflict(const ConflictInput& in, const ConflictRequest& request);
// Every declaration of the template (connections, functional specs, components) by JSON path,
// with the components it names and those its terms take: the set a conflict is drawn from.
struct Declaration {
  std::string json_path;
  std::vector<int> components;
  std::vector<int> placed;  // of them, those whose place or axis its terms read (the rest only by their sizes)
};
std::vector<Declaration> TemplateDeclarations(const MechanismTemplate& t);
// The options of the solver each test is made with: the session's, with the step tried once.
SolverOptions ConflictTestOptions(const SolverOptions& base);

// A declaration of the template by its JSON path, in words: "gear_rear meshing with gear_b
// (connections[7])"; the components it names go to *components.
std::string DescribeDeclaration(const MechanismTemplate& t, const std::string& json_path, std::vector<int>* components);

}  // namespace cogform
