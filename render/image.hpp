#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hexpen::render {

// An RGBA8 picture, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

// Throws RenderError naming the path when the file cannot be written.
void write_png(const Image& image, const std::string& path);

// Any PNG as RGBA8. Throws RenderError naming the path when it cannot be read.
Image read_png(const std::string& path);

}  // namespace hexpen::render
