#include "render/ink.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexpen::render {

void append_rectangle(float x0, float y0, float x1, float y1, const std::array<float, 4>& rgba,
                      std::vector<FlatVertex>& out) {
  out.insert(out.end(), {{x0, y0, rgba}, {x1, y0, rgba}, {x1, y1, rgba}, {x0, y0, rgba}, {x1, y1, rgba}, {x0, y1, rgba}});
}

void append_ink_ribbon(const std::vector<InkPoint>& points, const InkStyle& style, std::vector<FlatVertex>& out) {
  auto half_width = [&](const InkPoint& p) {
    const float pressure = std::isfinite(p.pressure) ? std::clamp(p.pressure, 0.0f, 1.0f) : 1.0f;
    return 0.5f * (style.min_width + pressure * (style.max_width - style.min_width));
  };
  const auto& c = style.rgba;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const float r = half_width(p);
    constexpr int kSides = 8;
    for (int k = 0; k < kSides; ++k) {
      const float a0 = float(2 * std::numbers::pi * k / kSides), a1 = float(2 * std::numbers::pi * (k + 1) / kSides);
      out.insert(out.end(), {{p.x, p.y, c},
                             {p.x + r * std::cos(a0), p.y + r * std::sin(a0), c},
                             {p.x + r * std::cos(a1), p.y + r * std::sin(a1), c}});
    }
    if (i == 0) continue;
    const auto& q = points[i - 1];
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
    const float dx = p.x - q.x, dy = p.y - q.y, len = std::hypot(dx, dy);
    if (len < 1e-6f) continue;
    const float nx = -dy / len, ny = dx / len, rq = half_width(q);
    const FlatVertex a{q.x + nx * rq, q.y + ny * rq, c}, b{q.x - nx * rq, q.y - ny * rq, c};
    const FlatVertex d{p.x + nx * r, p.y + ny * r, c}, e{p.x - nx * r, p.y - ny * r, c};
    out.insert(out.end(), {a, b, e, a, e, d});
  }
}

}  // namespace hexpen::render
