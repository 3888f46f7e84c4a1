#include "gestures/laplacian_smooth.hpp"

namespace hexpen::gestures {

Stroke2D laplacian_smooth(const Stroke2D& stroke, int iterations, double lambda) {
  Stroke2D cur = stroke;
  if (cur.size() < 3) return cur;
  Stroke2D next = cur;
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 1; i + 1 < cur.size(); ++i) {
      double mx = (cur[i - 1].x + cur[i + 1].x) / 2, my = (cur[i - 1].y + cur[i + 1].y) / 2;
      next[i].x = cur[i].x + lambda * (mx - cur[i].x);
      next[i].y = cur[i].y + lambda * (my - cur[i].y);
    }
    cur.swap(next);
    next = cur;
  }
  return cur;
}

}  // namespace hexpen::gestures
