// A picture of printed parts made by the project itself (README, the editor's preview, test
// artefacts): Embree rays from a camera, one colour per part, Lambert shading. Parts marked as
// sectioned (the body) are cut open by a plane, so that the mechanism inside shows.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "geometry/mesh.h"
#include "io/png_image.h"

namespace cogform {

struct RenderedMesh {
  const Mesh* mesh = nullptr;
  std::array<uint8_t, 3> colour{{200, 200, 200}};
  bool sectioned = false;  // hidden on the camera's side of the section plane
};

struct RenderView {
  Eigen::Vector3d eye = Eigen::Vector3d(300, -300, 250), target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_deg = 30;
  int width = 800, height = 600;
  Eigen::Vector3d section_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d section_normal = Eigen::Vector3d::UnitY();  // what lies on this side is removed
};

RgbImage RenderParts(const std::vector<RenderedMesh>& meshes, const RenderView& view);

// A view from the front left, above, that frames the box.
RenderView ViewOf(const Box3& box, int width, int height);

// A distinct colour for part k (the body is grey).
std::array<uint8_t, 3> PartColour(int k);

}  // namespace cogform
