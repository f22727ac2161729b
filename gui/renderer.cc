#define GL_GLEXT_PROTOTYPES
#include "gui/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stb_image_write.h>

#include "gui/gl_program.h"

namespace cogform::gui {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 view;
out vec3 view_normal;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  view_normal = mat3(view) * normal;
}
)";

// Two-sided headlight shading: parts seen from inside the transparent shape still read as solid.
const char* kFragmentShader = R"(#version 330 core
in vec3 view_normal;
uniform vec4 color;
uniform float lit;
out vec4 frag_color;
void main() {
  float l = abs(dot(normalize(view_normal), normalize(vec3(0.35, 0.45, 1.0))));
  float shade = mix(1.0, 0.3 + 0.7 * l, lit);
  frag_color = vec4(color.rgb * shade, color.a);
}
)";

}  // namespace

GpuMesh::~GpuMesh() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::Ensure() {
  if (vao_) return;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

void GpuMesh::Upload(const Mesh& mesh) {
  Ensure();
  std::vector<float> data;
  data.reserve(mesh.triangles.size() * 18);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    double len = n.norm();
    if (len > 0) n /= len;
    for (const Eigen::Vector3d* p : {&a, &b, &c})
      for (double v : {p->x(), p->y(), p->z(), n.x(), n.y(), n.z()}) data.push_back(static_cast<float>(v));
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_DYNAMIC_DRAW);
  count_ = static_cast<int>(mesh.triangles.size() * 3);
  is_lines_ = false;
}

void GpuMesh::UploadLines(const std::vector<Eigen::Vector3f>& ends) {
  Ensure();
  std::vector<float> data;
  for (const auto& p : ends)
    for (float v : {p.x(), p.y(), p.z(), 0.f, 0.f, 1.f}) data.push_back(v);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_DYNAMIC_DRAW);
  count_ = static_cast<int>(ends.size());
  is_lines_ = true;
}

void GpuMesh::Draw() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  glDrawArrays(is_lines_ ? GL_LINES : GL_TRIANGLES, 0, count_);
  glBindVertexArray(0);
}

bool Renderer::Init(std::string* error) {
  program_ = LinkProgram(kVertexShader, kFragmentShader, error);
  if (!program_) return false;
  mvp_ = glGetUniformLocation(program_, "mvp");
  view_ = glGetUniformLocation(program_, "view");
  color_ = glGetUniformLocation(program_, "color");
  lit_ = glGetUniformLocation(program_, "lit");
  return true;
}

void Renderer::BeginFrame(const std::array<int, 4>& viewport, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
  // Only the viewport: the panels around it are copied over their rectangles (gui/ui_layer.h).
  glDepthMask(GL_TRUE);  // a clear writes depth only through the depth mask
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  glClearColor(0.93f, 0.94f, 0.96f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  view_matrix_ = view;
  mvp_matrix_ = projection * view;
}

void Renderer::Use(const Eigen::Vector4f& color, bool lit) {
  glUseProgram(program_);
  glUniformMatrix4fv(mvp_, 1, GL_FALSE, mvp_matrix_.data());
  glUniformMatrix4fv(view_, 1, GL_FALSE, view_matrix_.data());
  glUniform4f(color_, color.x(), color.y(), color.z(), color.w());
  glUniform1f(lit_, lit ? 1.f : 0.f);
}

void Renderer::DrawOpaque(const GpuMesh& mesh, const Eigen::Vector4f& color) {
  Use(color, true);
  mesh.Draw();
}

void Renderer::DrawSolid(const GpuMesh& mesh, const Eigen::Vector4f& color) {
  Use(color, true);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  mesh.Draw();
  glDisable(GL_CULL_FACE);
}

void Renderer::DrawTransparent(const GpuMesh& mesh, const Eigen::Vector4f& color) {
  Use(color, true);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  // Front faces only: one pass (the far side of a closed shape adds cost, not information, and
  // halves the frame time on Mesa's software rasteriser).
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  mesh.Draw();
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Renderer::DrawLines(const GpuMesh& lines, const Eigen::Vector4f& color) {
  Use(color, false);
  lines.Draw();
}

std::vector<unsigned char> Renderer::ReadPixels(int width, int height) const {
  std::vector<unsigned char> flipped(static_cast<size_t>(width) * height * 3), rows(flipped.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  for (int y = 0; y < height; ++y)
    std::copy_n(&flipped[static_cast<size_t>(height - 1 - y) * width * 3], width * 3, &rows[static_cast<size_t>(y) * width * 3]);
  return rows;
}

bool WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb, std::string* error) {
  std::string tmp = path + ".tmp.png";
  if (!stbi_write_png(tmp.c_str(), width, height, 3, rgb.data(), width * 3)) {
    *error = "cannot write " + path;
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    *error = "cannot move the screenshot to " + path;
    return false;
  }
  return true;
}

}  // namespace cogform::gui
