#include "fabrication/primitive.h"

#include <algorithm>
#include <cmath>

#include "util/vec3.h"

namespace cogform {
namespace {

// sqrt(x^2 + y^2) without std::hypot's guard against overflow, which costs several times more
// and is never needed at millimetre scale (the sweeps call this hundreds of millions of times).
inline double Length(double x, double y) { return std::sqrt(x * x + y * y); }

// Exact distance of an extruded 2D region: d2 its 2D distance, z the height, h the half height.
double Extruded(double d2, double z, double h) {
  double wx = d2, wy = std::abs(z) - h;
  return std::min(std::max(wx, wy), 0.0) + Length(std::max(wx, 0.0), std::max(wy, 0.0));
}

// Exact distance to the axis-aligned rectangle |x| <= a, |y| <= b.
double Rectangle(double x, double y, double a, double b) {
  double qx = std::abs(x) - a, qy = std::abs(y) - b;
  return Length(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
}

}  // namespace

Eigen::Isometry3d FrameAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
  Eigen::Vector3d d = axis.normalized();
  double dd[3] = {d.x(), d.y(), d.z()}, u[3], v[3];
  PerpendicularFrame(dd, u, v);
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear().col(0) = Eigen::Vector3d(u[0], u[1], u[2]);
  f.linear().col(1) = Eigen::Vector3d(v[0], v[1], v[2]);
  f.linear().col(2) = d;
  f.translation() = centre;
  return f;
}

Primitive Primitive::Cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                              double half_length) {
  Primitive p;
  p.kind = Kind::kCylinder, p.a = radius, p.b = half_length, p.pose = FrameAlong(centre, axis);
  return p;
}

Primitive Primitive::Capsule(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                             double half_length) {
  Primitive p = Cylinder(centre, axis, radius, half_length);
  p.kind = Kind::kCapsule;
  return p;
}

Primitive Primitive::Box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half) {
  Primitive p;
  p.kind = Kind::kBox, p.a = half.x(), p.b = half.y(), p.c = half.z();
  p.pose.linear() = axes;
  p.pose.translation() = centre;
  return p;
}

Primitive Primitive::Slab(const Eigen::Vector3d& centre, const Eigen::Vector3d& along, const Eigen::Vector3d& normal,
                          double eye_radius, double half_span, double web_half_width, double half_thickness) {
  Primitive p;
  p.kind = Kind::kSlab, p.a = eye_radius, p.b = half_span, p.c = web_half_width, p.d = half_thickness;
  Eigen::Vector3d z = normal.normalized();
  Eigen::Vector3d x = (along - along.dot(z) * z).normalized();
  p.pose.linear().col(0) = x;
  p.pose.linear().col(1) = z.cross(x);
  p.pose.linear().col(2) = z;
  p.pose.translation() = centre;
  return p;
}

Primitive Primitive::HalfSpace(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  Primitive p;
  p.kind = Kind::kHalfSpace;
  p.pose = FrameAlong(point, normal);
  return p;
}

double Primitive::LocalDistance(const Eigen::Vector3d& q) const {
  switch (kind) {
    case Kind::kCylinder:
      return Extruded(Length(q.x(), q.y()) - a, q.z(), b);
    case Kind::kCapsule: {
      double z = std::clamp(q.z(), -b, b);
      return std::sqrt(q.x() * q.x() + q.y() * q.y() + (q.z() - z) * (q.z() - z)) - a;
    }
    case Kind::kBox: {
      Eigen::Vector3d w = q.cwiseAbs() - Eigen::Vector3d(a, b, c);
      return w.cwiseMax(0.0).norm() + std::min(w.maxCoeff(), 0.0);
    }
    case Kind::kSlab: {
      double discs = Length(std::abs(q.x()) - b, q.y()) - a;
      double d2 = std::min(discs, Rectangle(q.x(), q.y(), b, c));
      return Extruded(d2, q.z(), d);
    }
    case Kind::kHalfSpace:
      return q.z();
  }
  return 1e300;
}

double Primitive::BoundingRadius() const {
  switch (kind) {
    case Kind::kCylinder: return std::hypot(a, b) + grow;
    case Kind::kCapsule: return a + b + grow;
    case Kind::kBox: return std::sqrt(a * a + b * b + c * c) + grow;
    case Kind::kSlab: return std::hypot(b + std::max(a, c), d) + grow;
    case Kind::kHalfSpace: return 1e300;
  }
  return 1e300;
}

std::vector<std::pair<Eigen::Vector3d, double>> Primitive::CoveringBalls() const {
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  // The long axis (local), its half length, and the half size across it.
  Eigen::Vector3d along;
  double half, across;
  switch (kind) {
    case Kind::kCylinder: along = Eigen::Vector3d::UnitZ(), half = b, across = a; break;
    case Kind::kCapsule: along = Eigen::Vector3d::UnitZ(), half = b, across = a; break;
    case Kind::kSlab: along = Eigen::Vector3d::UnitX(), half = b, across = std::hypot(std::max(a, c), d); break;
    case Kind::kBox: {
      Eigen::Vector3d e(a, b, c);
      int k;
      e.maxCoeff(&k);
      along = Eigen::Vector3d::Unit(k), half = e[k];
      e[k] = 0;
      across = e.norm();
      break;
    }
    default:
      out.push_back({pose.translation(), 1e300});
      return out;
  }
  double step = std::max(across, 1e-3);
  int n = std::max(1, static_cast<int>(std::ceil(2 * half / step)));
  double piece = 2 * half / n;
  double r = std::hypot(across, 0.5 * piece) + grow;
  for (int k = 0; k < n; ++k) out.push_back({pose * (along * (-half + (k + 0.5) * piece)), r});
  return out;
}

Box3 Primitive::Bounds() const {
  Box3 box;
  if (kind == Kind::kHalfSpace) return box;
  Eigen::Vector3d e;
  switch (kind) {
    case Kind::kCylinder: e = Eigen::Vector3d(a, a, b); break;
    case Kind::kCapsule: e = Eigen::Vector3d(a, a, a + b); break;
    case Kind::kBox: e = Eigen::Vector3d(a, b, c); break;
    case Kind::kSlab: e = Eigen::Vector3d(a + b, std::max(a, c), d); break;
    default: e.setZero();
  }
  e.array() += grow;
  // The box of the rotated local box: |R| e about the centre.
  Eigen::Vector3d half = pose.linear().cwiseAbs() * e;
  box.Extend(pose.translation() - half);
  box.Extend(pose.translation() + half);
  return box;
}

}  // namespace cogform
