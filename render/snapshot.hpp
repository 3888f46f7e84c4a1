#pragma once
// Renders the model offscreen (hidden GLFW window + framebuffer object) into an Image.
#include "core/model.hpp"
#include "render/image.hpp"

namespace hexpen::render {

struct SnapshotOptions {
  int width = 800, height = 600;
  double yaw_deg = 30, pitch_deg = 25;
};

Image snapshot(const core::Model& model, const SnapshotOptions& options = {});

}  // namespace hexpen::render
