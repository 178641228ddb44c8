// An RGB image in memory, rows top-down, and its PNG file form.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace htamp::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3 bytes, first row = top of the picture

  Image() = default;
  Image(int w, int h, uint8_t fill = 0) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, fill) {}
  uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

// Throws htamp::InputError naming the path when it cannot be written or read.
void write_png(const Image& image, const std::string& path);
Image read_png(const std::string& path);

// `src` shrunk (box filter) or enlarged (nearest) to w x h.
Image resized(const Image& src, int w, int h);
// Copies `src` into `dst` with its top-left corner at (x, y), clipped to dst.
void paste(Image& dst, const Image& src, int x, int y);

}  // namespace htamp::render
