#include "gui/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogform::gui {
namespace {

constexpr double kMaxPitch = 1.55;                        // radians: short of looking straight down
constexpr double kMinDistance = 1.0, kMaxDistance = 1e5;  // mm

}  // namespace

void OrbitCamera::Frame(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect) {
  target_ = 0.5 * (lo + hi);
  double radius = std::max(1.0, 0.5 * (hi - lo).norm());
  double half_fov = std::atan(std::tan(0.5 * fov_y_) * std::min(1.0, aspect));  // the narrower one
  distance_ = radius / std::sin(half_fov) * 1.02;
  yaw_ = -0.6;
  pitch_ = 0.45;
}

void OrbitCamera::Orbit(double dx, double dy) {
  yaw_ -= dx * 0.008;
  pitch_ = std::clamp(pitch_ + dy * 0.008, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::Pan(double dx, double dy, int viewport_height) {
  // One pixel moves the target by the size of a pixel at the target's depth.
  double mm_per_pixel = 2 * distance_ * std::tan(0.5 * fov_y_) / std::max(1, viewport_height);
  target_ += (-dx * right() + dy * up()) * mm_per_pixel;
}

void OrbitCamera::Zoom(double steps) { distance_ = std::clamp(distance_ * std::pow(0.88, steps), kMinDistance, kMaxDistance); }

double OrbitCamera::PixelsPerMm(const Eigen::Vector3d& p, int viewport_height) const {
  const double depth = (p - eye()).dot(forward());
  if (depth <= 1e-9) return std::numeric_limits<double>::infinity();
  return std::max(1, viewport_height) / (2 * depth * std::tan(0.5 * fov_y_));
}

Eigen::Vector3d OrbitCamera::eye() const {
  return target_ + distance_ * Eigen::Vector3d(std::cos(pitch_) * std::cos(yaw_), std::cos(pitch_) * std::sin(yaw_),
                                               std::sin(pitch_));
}

Eigen::Vector3d OrbitCamera::right() const {
  return Eigen::Vector3d(-std::sin(yaw_), std::cos(yaw_), 0);
}

Eigen::Matrix4f OrbitCamera::View() const {
  Eigen::Vector3d f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m.cast<float>();
}

Eigen::Matrix4f OrbitCamera::Projection(double aspect) const {
  double n = std::max(0.1, distance_ * 0.01), f = distance_ * 20, t = 1 / std::tan(0.5 * fov_y_);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  return p.cast<float>();
}

void OrbitCamera::Ray(double px, double py, int width, int height, Eigen::Vector3d* origin, Eigen::Vector3d* dir) const {
  double t = std::tan(0.5 * fov_y_), aspect = double(width) / std::max(1, height);
  double x = (2 * (px + 0.5) / width - 1) * t * aspect, y = (1 - 2 * (py + 0.5) / height) * t;
  *origin = eye();
  *dir = (forward() + x * right() + y * up()).normalized();
}

bool OrbitCamera::Project(const Eigen::Vector3d& p, int width, int height, Eigen::Vector2d* pixel) const {
  Eigen::Vector3d v = p - eye();
  double depth = v.dot(forward());
  if (depth <= 1e-9) return false;
  double t = std::tan(0.5 * fov_y_), aspect = double(width) / std::max(1, height);
  double x = v.dot(right()) / depth / (t * aspect), y = v.dot(up()) / depth / t;
  *pixel = Eigen::Vector2d((x + 1) * 0.5 * width - 0.5, (1 - y) * 0.5 * height - 0.5);
  return true;
}

void OrbitCamera::SetPose(const CameraPose& p) {
  target_ = p.target;
  distance_ = std::clamp(p.distance, kMinDistance, kMaxDistance);
  yaw_ = p.yaw;
  pitch_ = std::clamp(p.pitch, -kMaxPitch, kMaxPitch);
}

}  // namespace cogform::gui
