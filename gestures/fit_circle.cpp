#include "gestures/fit_circle.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace hexpen::gestures {
namespace {

double rms_of(const Stroke2D& pts, double cx, double cy, double r) {
  double sum = 0;
  for (const auto& p : pts) {
    double e = std::hypot(p.x - cx, p.y - cy) - r;
    sum += e * e;
  }
  return std::sqrt(sum / pts.size());
}

}  // namespace

CircleFit fit_circle(const Stroke2D& pts) {
  CircleFit f;
  if (pts.size() < 3) return f;
  // Kasa: x^2 + y^2 + D x + E y + F = 0, linear least squares (centred for conditioning).
  double mx = 0, my = 0;
  for (const auto& p : pts) mx += p.x, my += p.y;
  mx /= pts.size(), my /= pts.size();
  Eigen::MatrixXd A(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double x = pts[i].x - mx, y = pts[i].y - my;
    A(i, 0) = x, A(i, 1) = y, A(i, 2) = 1;
    b(i) = -(x * x + y * y);
  }
  Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  double cx = -s(0) / 2, cy = -s(1) / 2, r2 = cx * cx + cy * cy - s(2);
  if (!std::isfinite(r2) || r2 <= 0) return f;
  double r = std::sqrt(r2);
  // Gauss-Newton on the geometric residuals d_i = |p_i - c| - r.
  for (int it = 0; it < 20; ++it) {
    Eigen::MatrixXd J(pts.size(), 3);
    Eigen::VectorXd res(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      double x = pts[i].x - mx - cx, y = pts[i].y - my - cy, d = std::hypot(x, y);
      if (d < 1e-12) d = 1e-12;
      J(i, 0) = -x / d, J(i, 1) = -y / d, J(i, 2) = -1;
      res(i) = d - r;
    }
    Eigen::Vector3d step = J.colPivHouseholderQr().solve(-res);
    cx += step(0), cy += step(1), r += step(2);
    if (step.norm() < 1e-12 * (1 + r)) break;
  }
  // Nearly collinear points fit a circle far larger than themselves: no finite circle.
  double extent = 0;
  for (const auto& p : pts) extent = std::max(extent, std::hypot(p.x - mx, p.y - my));
  if (!std::isfinite(r) || r <= 0 || r > 1e4 * extent) return f;
  f.cx = cx + mx, f.cy = cy + my, f.radius = r;
  f.rms = rms_of(pts, f.cx, f.cy, r);
  f.ok = true;
  return f;
}

}  // namespace hexpen::gestures
