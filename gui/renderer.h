// The OpenGL 3.3 core drawing of the viewport: flat-shaded triangle meshes with a colour and an
// alpha, and lines. World coordinates in mm; the camera supplies view and projection.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace cogform::gui {

// A mesh on the GPU, flat shaded (one normal per face); upload again to change it.
class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void Upload(const Mesh& mesh);
  void UploadLines(const std::vector<Eigen::Vector3f>& segment_ends);  // pairs of points
  void Draw() const;
  bool empty() const { return count_ == 0; }

 private:
  void Ensure();
  unsigned vao_ = 0, vbo_ = 0;
  int count_ = 0;
  bool is_lines_ = false;
};

class Renderer {
 public:
  bool Init(std::string* error);
  // Clears viewport {x, y from the bottom, width, height} (colour and depth) and draws into it
  // from now on.
  void BeginFrame(const std::array<int, 4>& viewport, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);
  void DrawOpaque(const GpuMesh& mesh, const Eigen::Vector4f& color);
  // An opaque closed mesh whose faces turn outwards (every component mesh): its back faces are
  // hidden behind its front ones, and not drawn. On a software rasteriser they cost as much as
  // the front ones (1.1 ms of the 2.6 ms that ROTORS' parts took).
  void DrawSolid(const GpuMesh& mesh, const Eigen::Vector4f& color);
  // Drawn after the opaque ones, without writing depth, front faces only.
  void DrawTransparent(const GpuMesh& mesh, const Eigen::Vector4f& color);
  void DrawLines(const GpuMesh& lines, const Eigen::Vector4f& color);
  // The framebuffer as RGB rows from the top (for screenshots).
  std::vector<unsigned char> ReadPixels(int width, int height) const;

 private:
  void Use(const Eigen::Vector4f& color, bool lit);
  unsigned program_ = 0;
  int mvp_ = -1, view_ = -1, color_ = -1, lit_ = -1;
  Eigen::Matrix4f view_matrix_, mvp_matrix_;
};

// Writes an RGB image as PNG; false with a message on failure.
bool WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb, std::string* error);

}  // namespace cogform::gui
