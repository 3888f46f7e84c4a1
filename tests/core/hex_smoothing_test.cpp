#include "core/hex_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/hex_quality.hpp"

namespace hexpen::core {
namespace {

// A 2 x 2 x 2 block of unit hexes (nodes i + 3 j + 9 k for i, j, k in 0..2).
struct Block {
  std::vector<MeshPoint> nodes;
  std::vector<Hex> hexes;
};

Block unit_block() {
  Block b;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) b.nodes.push_back({double(i), double(j), double(k)});
  auto at = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        b.hexes.push_back({at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k), at(i, j, k + 1), at(i + 1, j, k + 1),
                           at(i + 1, j + 1, k + 1), at(i, j + 1, k + 1)});
  return b;
}

// Each hex's scaled Jacobian, as smooth_hexes keeps them.
std::vector<double> qualities(const Block& b) {
  std::vector<double> q;
  for (const auto& h : b.hexes) {
    std::array<MeshPoint, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = b.nodes[h[i]];
    q.push_back(hex_scaled_jacobian(c));
  }
  return q;
}

double worst(const Block& b) {
  const auto q = qualities(b);
  return std::min(1.0, *std::min_element(q.begin(), q.end()));
}

// smooth_hexes on the block, its qualities from its nodes as they are.
int smooth(Block& b, const std::vector<NodeFreedom>& freedom, double threshold) {
  auto q = qualities(b);
  const int moves = smooth_hexes(b.nodes, b.hexes, freedom, threshold, q);
  EXPECT_EQ(q, qualities(b));  // kept current
  return moves;
}

constexpr int kCentre = 13, kTopMiddle = 22;  // (1, 1, 1) and (1, 1, 2)

TEST(SmoothHexes, MovesAFreeNodeBackTowardsTheCentreAndNeverLowersTheWorst) {
  Block b = unit_block();
  b.nodes[kCentre] = {1.6, 1.5, 1.3};
  const double before = worst(b);
  std::vector<NodeFreedom> freedom(b.nodes.size());
  freedom[kCentre] = {3, {MeshPoint{1, 0, 0}, MeshPoint{0, 1, 0}, MeshPoint{0, 0, 1}}};
  EXPECT_GT(smooth(b, freedom, 0.99), 0);
  EXPECT_GT(worst(b), before + 0.2);
  EXPECT_GT(worst(b), 0.99);
}

TEST(SmoothHexes, ANodeThatMayNotMoveStays) {
  Block b = unit_block();
  b.nodes[kCentre] = {1.6, 1.5, 1.3};
  const auto before = b.nodes;
  EXPECT_EQ(smooth(b, std::vector<NodeFreedom>(b.nodes.size()), 0.99), 0);
  EXPECT_EQ(b.nodes, before);
}

TEST(SmoothHexes, ANodeOnAPlaneMovesOnlyWithinIt) {
  // The top face's middle node pushed along the top (z = 2) and free to move in that plane only.
  Block b = unit_block();
  b.nodes[kTopMiddle] = {1.5, 1.4, 2};
  const double before = worst(b);
  std::vector<NodeFreedom> freedom(b.nodes.size());
  freedom[kTopMiddle] = {2, {MeshPoint{1, 0, 0}, MeshPoint{0, 1, 0}, MeshPoint{}}};
  smooth(b, freedom, 0.99);
  EXPECT_DOUBLE_EQ(b.nodes[kTopMiddle][2], 2);
  EXPECT_GT(worst(b), before);
  EXPECT_NEAR(b.nodes[kTopMiddle][0], 1, 0.01);
  EXPECT_NEAR(b.nodes[kTopMiddle][1], 1, 0.01);
}

TEST(SmoothHexes, NoEdgeGetsShorterThanHalfWhatItWas) {
  // A unit cube's corner over (0, 0, 0) raised to z = 3, free to move along z: its place is back
  // at z = 1, but its edge down to (0, 0, 0) may not get shorter than half its 3. (The scaled
  // Jacobian does not see an edge's length: searched on, a node may walk onto a neighbour.)
  Block b = unit_block();
  const int corner = 9;  // (0, 0, 1) of the lower left hex, over node 0
  b.hexes.resize(1);
  b.nodes[corner] = {0, 0, 3};
  const double before = worst(b);
  std::vector<NodeFreedom> freedom(b.nodes.size());
  freedom[corner] = {1, {MeshPoint{0, 0, 1}, MeshPoint{}, MeshPoint{}}};
  EXPECT_GT(smooth(b, freedom, 0.99), 0);
  EXPECT_GT(worst(b), before);
  EXPECT_NEAR(b.nodes[corner][2], 1.5, 0.01);
}

TEST(SmoothHexes, HexesOverTheThresholdAreLeftAlone) {
  // The centre pushed a little: every hex over 0.5, none moved at a threshold of 0.5.
  Block b = unit_block();
  b.nodes[kCentre] = {1.1, 1.05, 1};
  ASSERT_GT(worst(b), 0.5);
  std::vector<NodeFreedom> freedom(b.nodes.size());
  freedom[kCentre] = {3, {MeshPoint{1, 0, 0}, MeshPoint{0, 1, 0}, MeshPoint{0, 0, 1}}};
  EXPECT_EQ(smooth(b, freedom, 0.5), 0);
}

}  // namespace
}  // namespace hexpen::core
