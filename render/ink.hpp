#pragma once
// Live ink: a stroke as the pen draws it, a ribbon of triangles in window pixels whose width
// follows the pen's pressure, as drawing programs do. Plain geometry: no GL here.
#include <array>
#include <vector>

namespace hexpen::render {

struct InkPoint {
  float x = 0, y = 0;    // window pixels, origin top-left
  float pressure = 1;    // 0..1; the mouse draws with 1
};

// A vertex of 2D overlay triangles (ink, histogram bars) in window pixels.
struct FlatVertex {
  float x = 0, y = 0;
  std::array<float, 4> rgba{};
};

struct InkStyle {
  float min_width = 1.0f, max_width = 5.0f;  // px at pressure 0 and 1
  std::array<float, 4> rgba{0.08f, 0.1f, 0.35f, 1.0f};
};

// Triangles covering the stroke: a quad per segment, its ends as wide as the pressure there,
// and a small octagon at each point so the joints have no gaps. Appends to `out`.
void append_ink_ribbon(const std::vector<InkPoint>& points, const InkStyle& style, std::vector<FlatVertex>& out);

// An axis-aligned rectangle of two triangles. Appends to `out`.
void append_rectangle(float x0, float y0, float x1, float y1, const std::array<float, 4>& rgba,
                      std::vector<FlatVertex>& out);

}  // namespace hexpen::render
