// The expansion of a template's connections and functional specs into constraint terms
// (paper 4.1), and the makers of the terms that depend on the design's surroundings:
// collision pairs, containment and user placements.
#pragma once

#include <vector>

#include "constraints/collision_pair.h"
#include "constraints/constraint_term.h"
#include "geometry/sdf_grid.h"
#include "geometry/shape_segmentation.h"
#include "model/design.h"
#include "util/result.h"

namespace cogform {

// Mechanical (unary and binary) and functional hard constraints.
Result<std::vector<ConstraintTerm>> ExpandHardConstraints(const MechanismTemplate& t);

// Pairs of components that are connected (a < b, sorted): no COLLISION between them. A connection
// joins its two parts unless its catalogue entry says it does not (PARALLEL only keeps axes
// parallel); a handle joins the pin through the link end it sits on.
std::vector<std::pair<int, int>> ConnectedPairs(const MechanismTemplate& t);
// Every other pair (a < b, in order), so COLLISION applies between them: n^2 / 2 of them, for the
// motion check and the tests; the solver only makes the terms of pairs that come within reach.
std::vector<std::pair<int, int>> UnconnectedPairs(const MechanismTemplate& t);

// (handle, pin) pairs joined without a connection of their own: a handle is part of the link end
// it sits on, so the pin through that end holds it too (and they are not checked for collision).
std::vector<std::pair<int, int>> HandlesOnPins(const MechanismTemplate& t);

// Every part's collision samples at the design's sizes, made once and shared by all the pairs a
// part is in.
std::vector<SampleSet> CollisionSamples(const MechanismTemplate& t, const Design& design);
// The COLLISION measure of an unconnected pair, in the order given (blocks a, then b): the one
// the solver holds and the motion check reads, so that a pose the solver keeps clear reads clear.
// The term puts a ground plane second.
CollisionPair MakeCollisionPair(const MechanismTemplate& t, int a, int b, const std::vector<SampleSet>& samples);
// The order a pair's term takes its blocks in: a ground plane second (it has no samples of its
// own, so a's samples face its half-space). Anything that reads a term's residuals by index uses it.
std::pair<int, int> CollisionTermOrder(const MechanismTemplate& t, int a, int b);
ConstraintTerm MakeCollisionTerm(const MechanismTemplate& t, int a, int b, const std::vector<SampleSet>& samples);
// clearance: d_O + d_gap + safety margin (mm); weight: lambda of Eq. 6.
ConstraintTerm MakeContainmentTerm(const MechanismTemplate& t, const Design& design, int i,
                                   const SdfGrid* grid, double clearance, double weight);
// The outer half of a part kept outside the shape stays clearance (d_gap + safety) outside it (soft).
ConstraintTerm MakeExclusionTerm(const MechanismTemplate& t, const Design& design, int i, const SdfGrid* grid,
                                 double clearance, double weight);
// The same for the inner half of its face nothing is attached to (FreeFace), when it has one:
// functor "exclusion_free_face", a term of its own so that the fit's screening can leave it out.
std::optional<ConstraintTerm> MakeFreeFaceExclusionTerm(const MechanismTemplate& t, const Design& design, int i,
                                                        const SdfGrid* grid, double clearance, double weight);
ConstraintTerm MakeUserTerm(const MechanismTemplate& t, const UserConstraint& u);
// Containment per part (soft, like containment), margin mm clear:
// - a component of a part stays on the inner side of each of its planes (ShapePart::SolverPlanes:
//   its cutting planes, or for a part given by face labels the plane of its border), and an
//   inside component of the body stays out of each part, on the outer side of the part's plane
//   it is farthest out of in design (terms "part_side"); a labelled part whose border is not
//   near one plane gets none (it is checked, not solved for);
// - with a grid, a part's components that are not inside parts (its handles: no shell clearance,
//   they hold the part) lie in the shape's solid by the margin.
std::vector<ConstraintTerm> MakePartContainmentTerms(const MechanismTemplate& t, const Design& design,
                                                     const ShapeSegmentation& segmentation, const SdfGrid* grid,
                                                     double margin, double weight);

// The gear train from a driver motor to a wheel: meshing pairs (driver gear, driven gear).
Result<std::vector<std::pair<int, int>>> FindGearTrain(const MechanismTemplate& t, int motor, int wheel);

}  // namespace cogform
