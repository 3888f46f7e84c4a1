#include "gestures/fit_line.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace hexpen::gestures {

LineFit fit_line(const Stroke2D& pts) {
  LineFit f;
  if (pts.empty()) return f;
  for (const auto& p : pts) f.px += p.x, f.py += p.y;
  f.px /= pts.size(), f.py /= pts.size();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) {
    Eigen::Vector2d d(p.x - f.px, p.y - f.py);
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d dir = eig.eigenvectors().col(1);  // the largest eigenvalue's
  f.dx = dir.x(), f.dy = dir.y();
  f.rms = std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / pts.size());
  return f;
}

}  // namespace hexpen::gestures
