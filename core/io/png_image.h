// A plain RGB image and its PNG file (8 bits per channel, zlib-compressed), for the pictures the
// project renders itself (the export's preview).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "util/result.h"

namespace cogform {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, top row first, 3 bytes a pixel
  RgbImage() = default;
  RgbImage(int w, int h, uint8_t grey = 255) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3, grey) {}
  uint8_t* at(int x, int y) { return &pixels[(static_cast<size_t>(y) * width + x) * 3]; }
};

// The PNG file's bytes.
Result<std::string> EncodePng(const RgbImage& image);
Status WritePng(const RgbImage& image, const std::string& path);

}  // namespace cogform
