#include "gestures/fit_ellipse.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <numbers>

namespace hexpen::gestures {

EllipseFit fit_ellipse(const Stroke2D& pts) {
  EllipseFit f;
  if (pts.size() < 6) return f;
  double mx = 0, my = 0, scale = 0;
  for (const auto& p : pts) mx += p.x, my += p.y;
  mx /= pts.size(), my /= pts.size();
  for (const auto& p : pts) scale = std::max(scale, std::hypot(p.x - mx, p.y - my));
  if (scale <= 0) return f;
  const std::size_t n = pts.size();
  Eigen::MatrixXd D1(n, 3), D2(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    double x = (pts[i].x - mx) / scale, y = (pts[i].y - my) / scale;
    D1.row(i) << x * x, x * y, y * y;
    D2.row(i) << x, y, 1;
  }
  Eigen::Matrix3d S1 = D1.transpose() * D1, S2 = D1.transpose() * D2, S3 = D2.transpose() * D2;
  if (std::abs(S3.determinant()) < 1e-14) return f;
  Eigen::Matrix3d T = -S3.inverse() * S2.transpose();
  Eigen::Matrix3d M = S1 + S2 * T;
  Eigen::Matrix3d C1inv;
  C1inv << 0, 0, 0.5, 0, -1, 0, 0.5, 0, 0;
  M = C1inv * M;
  Eigen::EigenSolver<Eigen::Matrix3d> eig(M);
  int best = -1;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d v = eig.eigenvectors().col(k).real();
    if (4 * v(0) * v(2) - v(1) * v(1) > 0) best = k;
  }
  if (best < 0) return f;
  Eigen::Vector3d a1 = eig.eigenvectors().col(best).real();
  Eigen::Vector3d a2 = T * a1;
  const double A = a1(0), B = a1(1), C = a1(2), Dc = a2(0), E = a2(1), F = a2(2);
  // Centre, axes and angle of A x^2 + B xy + C y^2 + D x + E y + F = 0.
  const double den = B * B - 4 * A * C;
  if (std::abs(den) < 1e-14) return f;
  const double x0 = (2 * C * Dc - B * E) / den, y0 = (2 * A * E - B * Dc) / den;
  const double num = 2 * (A * E * E + C * Dc * Dc - B * Dc * E + den * F);
  const double root = std::sqrt((A - C) * (A - C) + B * B);
  const double s1 = -std::sqrt(std::max(0.0, num * (A + C + root))) / den;
  const double s2 = -std::sqrt(std::max(0.0, num * (A + C - root))) / den;
  if (!(s1 > 0) || !(s2 > 0) || !std::isfinite(s1) || !std::isfinite(s2)) return f;
  double theta = std::abs(B) < 1e-14 ? (A < C ? 0 : std::numbers::pi / 2) : std::atan2(C - A - root, B);
  double ra = s1, rb = s2;
  if (rb > ra) std::swap(ra, rb), theta += std::numbers::pi / 2;
  f.cx = x0 * scale + mx, f.cy = y0 * scale + my;
  f.a = ra * scale, f.b = rb * scale, f.rotation = theta;
  // Residual: distance from each point to the nearest of 720 points on the ellipse.
  constexpr int kSamples = 720;
  std::vector<std::pair<double, double>> curve(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    double t = 2 * std::numbers::pi * k / kSamples, c = std::cos(theta), s = std::sin(theta);
    double ex = f.a * std::cos(t), ey = f.b * std::sin(t);
    curve[k] = {f.cx + c * ex - s * ey, f.cy + s * ex + c * ey};
  }
  double sum = 0;
  for (const auto& p : pts) {
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& q : curve) best_d = std::min(best_d, std::hypot(p.x - q.first, p.y - q.second));
    sum += best_d * best_d;
  }
  f.rms = std::sqrt(sum / pts.size());
  f.ok = true;
  return f;
}

}  // namespace hexpen::gestures
