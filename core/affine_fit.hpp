#pragma once
// The least-squares affine map from points of a plane into space (Knupp's sweep node placement;
// Roca and Sarrate): a tapered sweep moves a source face's inner nodes by the map that best takes
// the face's boundary nodes to where the sweep puts them, which is exact wherever the boundary's
// image is an affine image of it (a frustum's ends, its layers). No OpenCASCADE here.
#include <array>
#include <optional>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hexpen::core {

class AffineMap {
 public:
  // The map taking each `from` (points of one plane) nearest to its `to`, in least squares;
  // nothing when the `from` points are (nearly) on one line, so that no plane map is defined.
  static std::optional<AffineMap> fit(const std::vector<MeshPoint>& from, const std::vector<MeshPoint>& to);
  MeshPoint operator()(const MeshPoint& p) const;

 private:
  MeshPoint origin_{}, u_{}, v_{};  // the `from` plane: its centroid and two unit axes
  std::array<std::array<double, 3>, 3> m_{};  // rows x, y, z of the image of (u, v, 1)
};

}  // namespace hexpen::core
