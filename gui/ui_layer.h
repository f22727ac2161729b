// Dear ImGui's windows kept in an off-screen image between frames. A frame whose draw lists are
// the same as the image's copies the image onto the window instead of drawing the panels again.
// On Mesa's software rasteriser the panels' text and widgets cost 3 to 5 ms of a 13 to 16 ms
// frame; the copy costs a fraction of that.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

struct ImDrawData;

namespace cogform::gui {

class UiLayer {
 public:
  UiLayer() = default;
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;
  // Makes its shader and buffers in the current OpenGL context; false with why not.
  bool Init(std::string* error);

  // Draws `data` over the window's framebuffer (width x height pixels). The image is drawn again
  // when the draw lists differ from the ones it holds, unless `may_hold` is set: then the image
  // drawn before is shown as it is. `opaque` are rectangles {x, y from the bottom, width,
  // height} that the windows cover completely (copied, not blended) and `background` fills them
  // before the windows are drawn. Returns whether the windows were drawn this frame.
  bool Draw(ImDrawData* data, int width, int height, bool may_hold, const std::vector<std::array<int, 4>>& opaque,
            const std::array<float, 4>& background);

 private:
  void Resize(int width, int height);
  void Composite(const std::vector<std::array<int, 4>>& opaque) const;

  unsigned framebuffer_ = 0, texture_ = 0, program_ = 0, vao_ = 0, vbo_ = 0;
  int width_ = 0, height_ = 0;
  uint64_t drawn_hash_ = 0;  // of the draw lists the image holds (0: none)
  // The rectangles the image's windows drew into, {x0, y0, x1, y1} from the bottom, in pixels.
  std::vector<std::array<int, 4>> drawn_rects_;
};

// A hash of everything a draw of `data` depends on: its vertices, indices, commands and size.
uint64_t HashDrawData(const ImDrawData& data);

}  // namespace cogform::gui
