#define GL_GLEXT_PROTOTYPES
#include "gui/ui_layer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "gui/gl_program.h"

namespace cogform::gui {
namespace {

// The layer holds premultiplied colour: ImGui blends colour by source alpha and adds alpha, so
// over transparent black a pixel ends as (colour x coverage, coverage). Laid over the window with
// (one, one minus source alpha) it gives what drawing the windows there directly gives.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";
const char* kFragmentShader = R"(#version 330 core
uniform sampler2D layer;
out vec4 frag_color;
void main() { frag_color = texelFetch(layer, ivec2(gl_FragCoord.xy), 0); }
)";

void Mix(uint64_t* h, std::string_view bytes) { *h = (*h ^ std::hash<std::string_view>()(bytes)) * 0x100000001b3ull; }

template <typename T>
std::string_view Bytes(const T* data, int count) {
  return {reinterpret_cast<const char*>(data), static_cast<size_t>(count) * sizeof(T)};
}

// Where a draw list can have drawn, {x0, y0, x1, y1} from the bottom in framebuffer pixels: its
// vertices' bounds, a pixel wider each way for anti-aliased edges, within the scissor of its
// commands' clip rectangles and the framebuffer; empty when it draws nothing. ImGui's
// coordinates are the window's: `scale` (the draw data's FramebufferScale) takes them to pixels.
std::array<int, 4> DrawnRect(const ImDrawList& list, ImVec2 scale, int width, int height) {
  if (list.VtxBuffer.Size == 0 || list.CmdBuffer.Size == 0) return {0, 0, 0, 0};
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (const ImDrawVert& v : list.VtxBuffer)
    x0 = std::min(x0, v.pos.x), y0 = std::min(y0, v.pos.y), x1 = std::max(x1, v.pos.x), y1 = std::max(y1, v.pos.y);
  float cx0 = 1e9f, cy0 = 1e9f, cx1 = -1e9f, cy1 = -1e9f;
  for (const ImDrawCmd& c : list.CmdBuffer)
    cx0 = std::min(cx0, c.ClipRect.x), cy0 = std::min(cy0, c.ClipRect.y), cx1 = std::max(cx1, c.ClipRect.z), cy1 = std::max(cy1, c.ClipRect.w);
  // The backend scissors to the clip rectangle truncated to whole pixels.
  const int left = std::max({static_cast<int>(std::floor(x0 * scale.x)) - 1, static_cast<int>(cx0 * scale.x), 0});
  const int right = std::min({static_cast<int>(std::ceil(x1 * scale.x)) + 1, static_cast<int>(cx1 * scale.x), width});
  const int top = std::max({static_cast<int>(std::floor(y0 * scale.y)) - 1, static_cast<int>(cy0 * scale.y), 0});
  const int bottom = std::min({static_cast<int>(std::ceil(y1 * scale.y)) + 1, static_cast<int>(cy1 * scale.y), height});
  if (right <= left || bottom <= top) return {0, 0, 0, 0};
  return {left, height - bottom, right, height - top};
}

// The parts of rectangles {x0, y0, x1, y1} outside `cut`, as rectangles that do not overlap.
std::vector<std::array<int, 4>> Subtract(const std::vector<std::array<int, 4>>& rects, const std::array<int, 4>& cut) {
  std::vector<std::array<int, 4>> out;
  for (const auto& r : rects) {
    if (cut[0] >= r[2] || cut[2] <= r[0] || cut[1] >= r[3] || cut[3] <= r[1]) {
      out.push_back(r);
      continue;
    }
    // Below and above the cut across the whole width, then left and right of it between them.
    const int y0 = std::max(r[1], cut[1]), y1 = std::min(r[3], cut[3]);
    if (r[1] < y0) out.push_back({r[0], r[1], r[2], y0});
    if (y1 < r[3]) out.push_back({r[0], y1, r[2], r[3]});
    if (r[0] < cut[0]) out.push_back({r[0], y0, cut[0], y1});
    if (cut[2] < r[2]) out.push_back({cut[2], y0, r[2], y1});
  }
  return out;
}

}  // namespace

uint64_t HashDrawData(const ImDrawData& data) {
  uint64_t h = 0xcbf29ce484222325ull;
  const float size[2] = {data.DisplaySize.x, data.DisplaySize.y};
  Mix(&h, Bytes(size, 2));
  for (int i = 0; i < data.CmdListsCount; ++i) {
    const ImDrawList& list = *data.CmdLists[i];
    Mix(&h, Bytes(list.VtxBuffer.Data, list.VtxBuffer.Size));
    Mix(&h, Bytes(list.IdxBuffer.Data, list.IdxBuffer.Size));
    for (const ImDrawCmd& c : list.CmdBuffer) {
      const uint64_t fields[4] = {reinterpret_cast<uint64_t>(c.TextureId), c.VtxOffset, c.IdxOffset, c.ElemCount};
      Mix(&h, Bytes(&c.ClipRect.x, 4));
      Mix(&h, Bytes(fields, 4));
    }
  }
  return h ? h : 1;
}

UiLayer::~UiLayer() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
  if (program_) glDeleteProgram(program_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

bool UiLayer::Init(std::string* error) {
  program_ = LinkProgram(kVertexShader, kFragmentShader, error);
  if (!program_) return false;
  glGenFramebuffers(1, &framebuffer_);
  glGenTextures(1, &texture_);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  return true;
}

void UiLayer::Resize(int width, int height) {
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  width_ = width, height_ = height;
  drawn_hash_ = 0;
}

bool UiLayer::Draw(ImDrawData* data, int width, int height, bool may_hold, const std::vector<std::array<int, 4>>& opaque,
                   const std::array<float, 4>& background) {
  if (width <= 0 || height <= 0 || !program_) return false;
  if (width != width_ || height != height_) Resize(width, height);
  // A held image stands whatever the lists hold: they are hashed only when they may replace it.
  const bool may_change = drawn_hash_ == 0 || !may_hold;
  const uint64_t hash = may_change ? HashDrawData(*data) : drawn_hash_;
  const bool redraw = may_change && hash != drawn_hash_;
  if (redraw) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    // The covered rectangles' background as a clear, not a blended quad per pixel.
    glEnable(GL_SCISSOR_TEST);
    glClearColor(background[0], background[1], background[2], 1);
    for (const auto& r : opaque) {
      glScissor(r[0], r[1], r[2], r[3]);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    drawn_hash_ = hash;
    drawn_rects_.clear();
    for (int i = 0; i < data->CmdListsCount; ++i) {
      std::array<int, 4> r = DrawnRect(*data->CmdLists[i], data->FramebufferScale, width, height);
      if (r[2] > r[0] && r[3] > r[1]) drawn_rects_.push_back(r);
    }
  }
  Composite(opaque);
  return redraw;
}

void UiLayer::Composite(const std::vector<std::array<int, 4>>& opaque) const {
  // The covered rectangles are copied (on llvmpipe a memory copy when the formats agree).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  for (const auto& r : opaque)
    glBlitFramebuffer(r[0], r[1], r[0] + r[2], r[1] + r[3], r[0], r[1], r[0] + r[2], r[1] + r[3], GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // The rest of what the windows drew (windows over the viewport, tooltips, popups, borders a
  // pixel past a panel) is laid over the window: the drawn rectangles less the copied ones, cut
  // into pieces that do not overlap, so that no pixel is laid over twice.
  std::vector<std::array<int, 4>> pieces;
  for (const auto& drawn : drawn_rects_) {
    std::vector<std::array<int, 4>> left{drawn};
    for (const auto& r : opaque) left = Subtract(left, {r[0], r[1], r[0] + r[2], r[1] + r[3]});
    for (const auto& p : pieces) left = Subtract(left, p);
    pieces.insert(pieces.end(), left.begin(), left.end());
  }
  std::vector<float> quads;
  for (const auto& d : pieces) {
    const float x0 = 2.f * d[0] / width_ - 1, x1 = 2.f * d[2] / width_ - 1;
    const float y0 = 2.f * d[1] / height_ - 1, y1 = 2.f * d[3] / height_ - 1;
    for (float v : {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1}) quads.push_back(v);
  }
  if (quads.empty()) return;
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glUniform1i(glGetUniformLocation(program_, "layer"), 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, quads.size() * sizeof(float), quads.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<int>(quads.size() / 2));
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
}

}  // namespace cogform::gui
