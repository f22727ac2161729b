// Triangle meshes of components for drawing and picking: cylinders for axles, wheels and motors,
// a toothed prism for spur gears (teeth rounded to whole ones), a box for the steering beam. In
// world coordinates (mm), built from the component's current state. The ground plane has none.
#pragma once

#include "geometry/mesh.h"
#include "model/component_kind.h"
#include "model/design.h"

namespace cogform {

// segments: facets around a cylinder; spin turns the part about its axis (rad), which shows on
// toothed, elliptic and bladed parts.
Mesh ComponentMesh(ComponentKind kind, const ComponentState& state, int segments = 32, double spin = 0);

// The closest hit of a ray with a mesh (Moller-Trumbore); false when it misses. t is the ray
// parameter (origin + t * direction), direction need not be unit.
bool RayHitsMesh(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double* t);

}  // namespace cogform
