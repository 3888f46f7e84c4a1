#include "gestures/resample.hpp"

#include <cmath>
#include <stdexcept>

#include "gestures/path_length.hpp"

namespace hexpen::gestures {
namespace {

Point2 lerp(const Point2& a, const Point2& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.t_ms + u * (b.t_ms - a.t_ms),
          a.pressure + u * (b.pressure - a.pressure)};
}

}  // namespace

Stroke2D resample(const Stroke2D& stroke, int n) {
  if (n < 2) throw std::invalid_argument("resample: need at least 2 points");
  if (stroke.empty()) return {};
  const double total = path_length(stroke);
  if (total <= 0) return Stroke2D(n, stroke.front());

  const double step = total / (n - 1);
  Stroke2D out;
  out.reserve(n);
  out.push_back(stroke.front());
  // Walk the segments once, emitting a point each time the travelled length passes k * step.
  double travelled = 0;
  for (std::size_t i = 1; i < stroke.size() && static_cast<int>(out.size()) < n - 1; ++i) {
    const Point2& a = stroke[i - 1];
    const Point2& b = stroke[i];
    double seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > 0 && static_cast<int>(out.size()) < n - 1) {
      double target = out.size() * step;
      if (travelled + seg < target) break;
      out.push_back(lerp(a, b, (target - travelled) / seg));
    }
    travelled += seg;
  }
  while (static_cast<int>(out.size()) < n) out.push_back(stroke.back());
  out.back() = stroke.back();
  return out;
}

}  // namespace hexpen::gestures
