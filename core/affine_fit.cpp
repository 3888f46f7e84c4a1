#include "core/affine_fit.hpp"

#include <Eigen/Dense>

namespace hexpen::core {

// Fixed-size Eigen types only: libgmsh exports its own instantiations of Eigen's dynamic-size
// solvers (ColPivHouseholderQR<MatrixXd>), and one of ours would be bound in their place.
std::optional<AffineMap> AffineMap::fit(const std::vector<MeshPoint>& from, const std::vector<MeshPoint>& to) {
  if (from.size() < 3 || to.size() != from.size()) return std::nullopt;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : from) centre += Eigen::Vector3d(p[0], p[1], p[2]) / double(from.size());
  // The plane's axes: the two principal directions of the `from` points.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : from) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - centre;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(scatter);  // eigenvalues ascending
  const auto& spread = principal.eigenvalues();
  if (!(spread(2) > 0) || spread(1) < 1e-18 * spread(2)) return std::nullopt;
  const Eigen::Vector3d u = principal.eigenvectors().col(2), v = principal.eigenvectors().col(1);
  // Least squares through the normal equations: rows (x, y, 1) of the plane's coordinates.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero(), atq = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(from[i][0], from[i][1], from[i][2]) - centre;
    const Eigen::Vector3d row(d.dot(u), d.dot(v), 1);
    ata += row * row.transpose();
    atq += row * Eigen::RowVector3d(to[i][0], to[i][1], to[i][2]);
  }
  const Eigen::Matrix3d m = ata.ldlt().solve(atq);  // rows: the images of x, y and 1
  AffineMap map;
  for (int c = 0; c < 3; ++c) {
    map.origin_[c] = centre(c), map.u_[c] = u(c), map.v_[c] = v(c);
    for (int r = 0; r < 3; ++r) map.m_[c][r] = m(r, c);
  }
  return map;
}

MeshPoint AffineMap::operator()(const MeshPoint& p) const {
  double x = 0, y = 0;
  for (int c = 0; c < 3; ++c) x += (p[c] - origin_[c]) * u_[c], y += (p[c] - origin_[c]) * v_[c];
  return {m_[0][0] * x + m_[0][1] * y + m_[0][2], m_[1][0] * x + m_[1][1] * y + m_[1][2],
          m_[2][0] * x + m_[2][1] * y + m_[2][2]};
}

}  // namespace hexpen::core
