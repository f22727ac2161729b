// Orbit camera with the conventions of Blender and MeshLab: orbit about a target, pan in the
// view plane, zoom towards the target; +Z is up. Pure maths, no OpenGL, so tests can use it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cogform::gui {

// Where the camera is, as a saved session keeps it (gui/view_json.h reads and writes it).
struct CameraPose {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 400;  // mm
  double yaw = -0.6;      // about +Z, radians
  double pitch = 0.45;    // above the horizon, radians
};

class OrbitCamera {
 public:
  // Looks at the box from the front-left, above, so the whole box fits a view of this aspect
  // (width / height).
  void Frame(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect);
  void Orbit(double dx_pixels, double dy_pixels);
  void Pan(double dx_pixels, double dy_pixels, int viewport_height);
  void Zoom(double wheel_steps);

  Eigen::Vector3d eye() const;
  Eigen::Vector3d forward() const { return (target_ - eye()).normalized(); }
  Eigen::Vector3d right() const;
  Eigen::Vector3d up() const { return right().cross(forward()); }
  Eigen::Matrix4f View() const;
  Eigen::Matrix4f Projection(double aspect) const;
  // The ray through a pixel (origin at the eye, unit direction); pixels from the top-left.
  void Ray(double px, double py, int width, int height, Eigen::Vector3d* origin, Eigen::Vector3d* dir) const;
  // How many pixels a millimetre spans at a world point, across the view (infinite behind the eye).
  double PixelsPerMm(const Eigen::Vector3d& p, int viewport_height) const;
  // Where a world point lands in the window (pixels from the top-left); false when behind.
  bool Project(const Eigen::Vector3d& p, int width, int height, Eigen::Vector2d* pixel) const;

  CameraPose pose() const { return {target_, distance_, yaw_, pitch_}; }
  void SetPose(const CameraPose& p);  // distance and pitch kept within what Zoom and Orbit allow

  double distance() const { return distance_; }

 private:
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double distance_ = 400;      // mm
  double yaw_ = -0.6;          // about +Z, radians
  double pitch_ = 0.45;        // above the horizon, radians
  double fov_y_ = 0.7;         // radians
};

}  // namespace cogform::gui
