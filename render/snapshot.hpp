#pragma once
// Renders the model offscreen (hidden GLFW window + framebuffer object) into an Image.
#include <array>
#include <map>

#include "core/model.hpp"
#include "render/image.hpp"

namespace hexpen::render {

struct SnapshotOptions {
  int width = 800, height = 600;
  double yaw_deg = 30, pitch_deg = 25;
  std::map<int, std::array<float, 3>> surface_colours;  // by surface ID; others get the palette
};

// Colours for the sweep verdict of each volume (core/sweep_mesher.hpp): a sweepable volume's
// source surfaces blue, target surfaces red, the rest green; a volume that cannot be swept grey.
std::map<int, std::array<float, 3>> sweep_region_colours(const core::Model& model);

Image snapshot(const core::Model& model, const SnapshotOptions& options = {});

}  // namespace hexpen::render
