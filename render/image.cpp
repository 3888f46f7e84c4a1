#include "render/image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "render/render_error.hpp"

namespace hexpen::render {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw RenderError(path + ": empty image");
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw RenderError(path + ": cannot write PNG");
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw RenderError(path + ": cannot read the PNG: " + (stbi_failure_reason() ? stbi_failure_reason() : "?"));
  Image image{w, h, std::vector<std::uint8_t>(data, data + std::size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace hexpen::render
