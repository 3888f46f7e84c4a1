#pragma once
// Private to core/: a blue-noise subset of a point cloud, for sampling the boundary evenly.
#include <array>
#include <cstddef>
#include <vector>

namespace hexpen::core {

// The indices of the points kept by walking them in order and keeping each one that lies at
// least `r` from every point kept before it. The kept points are at least r apart, and, when the
// cloud is dense, every point of the cloud is within r of one kept: a sampling with no clumps and
// no holes, where independent random points leave gaps several times their mean spacing.
std::vector<std::size_t> spread_subset(const std::vector<std::array<double, 3>>& points, double r);

}  // namespace hexpen::core
