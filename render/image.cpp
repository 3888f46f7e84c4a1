#include "render/image.hpp"

#include <stb/stb_image_write.h>

#include "render/render_error.hpp"

namespace hexpen::render {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw RenderError(path + ": empty image");
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw RenderError(path + ": cannot write PNG");
}

}  // namespace hexpen::render
