// Closed-form solids with exact signed distances (mm, negative inside): what cutaways, bores,
// fixations and half-space cuts are made of. A primitive lives in its own frame (its axis is local
// z) placed in the world by an isometry; growing it by g rounds it outwards by g.
#pragma once

#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "geometry/mesh.h"

namespace cogform {

struct Primitive {
  enum class Kind {
    kCylinder,   // radius a, half length b along z
    kCapsule,    // segment z in [-b, b] swept by a ball of radius a
    kBox,        // half extents a, b, c along x, y, z
    kSlab,       // a link plate: discs of radius a at x = +-b, a web of half width c along y between them, half thickness d along z
    kHalfSpace,  // z <= 0
  };
  Kind kind = Kind::kCylinder;
  double a = 0, b = 0, c = 0, d = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world from local
  double grow = 0;                                         // mm added outwards

  static Primitive Cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double half_length);
  static Primitive Capsule(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double half_length);
  // A box along its frame: x, y, z are the columns of axes (orthonormal).
  static Primitive Box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half_extents);
  static Primitive Slab(const Eigen::Vector3d& centre, const Eigen::Vector3d& along, const Eigen::Vector3d& normal,
                        double eye_radius, double half_span, double web_half_width, double half_thickness);
  // The solid behind the plane: normal points out of it.
  static Primitive HalfSpace(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

  double Distance(const Eigen::Vector3d& world) const { return LocalDistance(pose.inverse() * world) - grow; }
  double LocalDistance(const Eigen::Vector3d& p) const;
  // World bounds including the growth (empty for a half-space, which has none).
  Box3 Bounds() const;
  // The radius of a ball about the frame's origin holding the whole solid (the half-space: infinite).
  double BoundingRadius() const;
  // Balls (world centre, radius) that together hold the solid: along its long axis, a ball per
  // step of its thickness (a long pin is not one big ball).
  std::vector<std::pair<Eigen::Vector3d, double>> CoveringBalls() const;
  bool is_axisymmetric() const { return kind == Kind::kCylinder || kind == Kind::kCapsule; }
  Primitive Moved(const Eigen::Isometry3d& motion) const {
    Primitive p = *this;
    p.pose = motion * pose;
    return p;
  }
};

// A frame whose z axis is the given one (the rest chosen as PerpendicularFrame does).
Eigen::Isometry3d FrameAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis);

}  // namespace cogform
