// Printable component solids (paper 7, component geometry G_C), generated at their final size
// from the design: involute spur gears, bevel gears (Tredgold's back-cone teeth lofted to the
// apex), elliptic gears (teeth enveloped along the pitch ellipse), axles, wheels with hubs,
// propellers, driving disks, link plates with eyes, pins, handles, split boards, steering beams.
// Motors are bought, not printed: they get a holder (fixation.h). Bores are not part of these
// solids: the assembly cuts them where a shaft passes (assembly.h).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fabrication/fab_options.h"
#include "fabrication/polygon2d.h"
#include "fabrication/primitive.h"
#include "geometry/mesh.h"
#include "model/design.h"
#include "util/result.h"

namespace cogform {

// What the plan decided for one component before its solid is built.
struct SolidPlan {
  bool is_printed = true;
  std::string not_printed;  // why not ("bought: a motor", "the ground")
  // Gears: whole teeth, module, profile shift x (spur), the spin of tooth 0's centre from the
  // axis frame's u (rad), and for bevel gears the pitch cone (its apex and half angle).
  int teeth = 0;
  double module = 0, shift = 0, phase = 0;
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  double pitch_angle = 0;
  double face_width = 0;  // bevel: along the cone, mm
  // Links (bars, rods): the normal of their plate (the pins' axis) and the radius of each end's
  // eye (end- then end+), 0 where no pin passes.
  Eigen::Vector3d plate_normal = Eigen::Vector3d::UnitZ();
  std::array<double, 2> eye_radius{{0, 0}};
  // Steering beams: the shaft the beam turns about (the box's second axis).
  Eigen::Vector3d shaft_axis = Eigen::Vector3d::UnitZ();
};

// Whole teeth (refused otherwise, naming the gear and its count), profile shifts that keep every
// spur mesh's centre distance, tooth phases so every meshing pair starts with a tooth in a space,
// link eyes that hold their pins' bores. Problems that stop the export are returned as an error.
Result<std::vector<SolidPlan>> PlanSolids(const MechanismTemplate& t, const Design& d, const FabOptions& options,
                                          double d_gap);

// A shell of a solid that is a solid of revolution, given exactly: the profile (r, z) about the
// frame's z axis that RevolveProfile meshed. A part's grid takes its distances from it rather than
// from the mesh's triangles: the true round surface, and several times faster than voxelising
// the triangles of a wheel at a gear's fine voxel.
struct RevolvedShell {
  size_t shell = 0;  // index into ComponentSolid::shells
  Polygon2 profile;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  double Distance(const Eigen::Vector3d& world) const;  // exact, negative inside
  Box3 Bounds() const;                                  // world box
};

// A shell that is a prism, given exactly: the outline (counter-clockwise, in the frame's x-y
// plane) that ExtrudeOutline meshed between z0 and z1. Where the frame's axis is a grid axis a
// part's grid takes its distances from the outline (FabGrid::FromPrism), not from the triangles.
struct ExtrudedShell {
  size_t shell = 0;  // index into ComponentSolid::shells
  Polygon2 outline;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  double z0 = 0, z1 = 0;
};

// The solid of a component: closed meshes in world mm (a propeller's hub and blades are separate
// shells that overlap), and those of them that are solids of revolution exactly.
struct ComponentSolid {
  std::vector<Mesh> shells;
  std::vector<RevolvedShell> revolved;
  std::vector<ExtrudedShell> extruded;
  bool empty() const { return shells.empty(); }
  // Adds a prism: its mesh and its exact form.
  Status AddExtruded(const Polygon2& outline, const Eigen::Isometry3d& frame, double z0, double z1);
  // Adds a solid of revolution: its mesh (round to 0.01 mm) and its exact form.
  Status AddRevolved(const Polygon2& profile, const Eigen::Isometry3d& frame);
  // A cylinder of radius r about the frame's z axis from z0 to z1.
  Status AddCylinder(const Eigen::Isometry3d& frame, double r, double z0, double z1);
};

// The solid of component i at its design pose; empty when the component is not printed.
Result<ComponentSolid> BuildSolid(const MechanismTemplate& t, const Design& d, int i, const SolidPlan& plan,
                                  const FabOptions& options);

// Closed-form solids that hold the built solid (what its cutaways sweep): cylinders about the axis
// for round parts, link plates, boxes.
std::vector<Primitive> SolidEnvelope(const MechanismTemplate& t, const Design& d, int i, const SolidPlan& plan,
                                     const std::vector<Mesh>& solid);

}  // namespace cogform
