#pragma once
// Renders offscreen (hidden GLFW window + framebuffer object) into an Image: the model, a
// mesh, anything a Scene holds, with a 2D overlay on top.
#include <array>
#include <vector>

#include "core/model.hpp"
#include "render/image.hpp"
#include "render/ink.hpp"
#include "render/scene.hpp"

namespace hexpen::render {

// The picture's size and view; what is in it is the Scene's business (render/scene.hpp).
struct SnapshotOptions {
  int width = 800, height = 600;
  double yaw_deg = 30, pitch_deg = 25;
};

// The model's surfaces (palette colours) and curves, framed in the view.
Image snapshot(const core::Model& model, const SnapshotOptions& options = {});

// A scene framed in the view, then `overlay` (window pixels) over it.
Image snapshot(const Scene& scene, const std::vector<FlatVertex>& overlay, const SnapshotOptions& options);

// A hex mesh in its quality colours under the model's curves, with the quality histogram in the
// lower left corner.
Image mesh_snapshot(const core::HexMesh& mesh, const std::vector<double>& scaled_jacobian, const core::Model& model,
                    const SnapshotOptions& options);

}  // namespace hexpen::render
