#include "io/png_image.h"

#include <zlib.h>

#include "io/json_util.h"

namespace cogform {
namespace {

void Put32(std::string* s, uint32_t v) {
  for (int k = 3; k >= 0; --k) s->push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void Chunk(std::string* out, const char* type, const std::string& data) {
  Put32(out, static_cast<uint32_t>(data.size()));
  std::string body = std::string(type, 4) + data;
  out->append(body);
  Put32(out, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

}  // namespace

Result<std::string> EncodePng(const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != static_cast<size_t>(image.width) * image.height * 3)
    return MakeError("the image has no pixels");
  std::string raw;
  raw.reserve(static_cast<size_t>(image.height) * (image.width * 3 + 1));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);  // no filter
    raw.append(reinterpret_cast<const char*>(&image.pixels[static_cast<size_t>(y) * image.width * 3]), image.width * 3);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&packed[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK)
    return MakeError("zlib could not compress the image");
  packed.resize(size);
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string header;
  Put32(&header, static_cast<uint32_t>(image.width));
  Put32(&header, static_cast<uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter, no interlace
  Chunk(&out, "IHDR", header);
  Chunk(&out, "IDAT", packed);
  Chunk(&out, "IEND", "");
  return out;
}

Status WritePng(const RgbImage& image, const std::string& path) {
  auto bytes = EncodePng(image);
  if (!bytes) return bytes.error();
  return WriteFileAtomically(path, *bytes);
}

}  // namespace cogform
