#include "core/affine_fit.hpp"

#include <Eigen/Dense>

namespace hexpen::core {

std::optional<AffineMap> AffineMap::fit(const std::vector<MeshPoint>& from, const std::vector<MeshPoint>& to) {
  const auto n = Eigen::Index(from.size());
  if (n < 3 || to.size() != from.size()) return std::nullopt;
  Eigen::MatrixXd p(n, 3), q(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) p(i, c) = from[i][c], q(i, c) = to[i][c];
  const Eigen::RowVector3d centre = p.colwise().mean();
  const Eigen::MatrixXd centred = p.rowwise() - centre;
  // The plane's axes: the two principal directions of the `from` points.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  if (s(0) <= 0 || s(1) < 1e-9 * s(0)) return std::nullopt;
  const Eigen::Vector3d u = svd.matrixV().col(0), v = svd.matrixV().col(1);
  Eigen::MatrixXd a(n, 3);
  a.col(0) = centred * u, a.col(1) = centred * v, a.col(2).setOnes();
  const Eigen::MatrixXd m = a.colPivHouseholderQr().solve(q);  // 3 x 3: rows u, v, 1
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
