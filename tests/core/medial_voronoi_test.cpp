// The medial object straight from labelled boundary samples (core/medial_voronoi.hpp).
#include "core/medial_voronoi.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hexpen::core {
namespace {

// A 4 x 3 x 1 box's faces sampled on grids of spacing h, kept h/2 off the edges; faces are
// labelled 1 to 6.
std::vector<BoundarySample> box_samples(double h) {
  const double size[3] = {4, 3, 1};
  std::vector<BoundarySample> out;
  int label = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      ++label;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (double a = h / 2; a < size[u]; a += h)
        for (double b = h / 2; b < size[v]; b += h) {
          BoundarySample s;
          s.point[axis] = side * size[axis], s.point[u] = a, s.point[v] = b;
          s.normal[axis] = side ? 1 : -1;
          s.label = label;
          out.push_back(s);
        }
    }
  return out;
}

bool names(const MedialResult& m, int label) {
  for (const auto& s : m.sheets)
    if (s.label_a == label || s.label_b == label) return true;
  for (const auto& c : m.curves)
    if (std::count(c.labels.begin(), c.labels.end(), label)) return true;
  for (const auto& v : m.vertices)
    if (std::count(v.labels.begin(), v.labels.end(), label)) return true;
  return false;
}

// Concave edges that meet at a vertex both sample it. Of samples at one point the first (the
// lowest index) stands for it, on any number of threads: the triangulation keeps one vertex
// there, and which one it met first used to decide the labels around it from run to run.
TEST(MedialVoronoi, OfSamplesAtOnePointTheFirstIsKept) {
  const double h = 0.125;
  const std::vector<BoundarySample> plain = box_samples(h);
  std::vector<BoundarySample> doubled = plain;
  for (std::size_t i = 0; i < plain.size(); i += 7) {
    BoundarySample copy = plain[i];
    copy.label = 99;  // an entity that is not there
    doubled.push_back(copy);
  }
  const auto reference = medial_from_samples(plain, {}, {}, h, 1);
  ASSERT_FALSE(reference.sheets.empty());
  for (unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const auto m = medial_from_samples(doubled, {}, {}, h, threads);
    EXPECT_FALSE(names(m, 99));
    ASSERT_EQ(m.sheets.size(), reference.sheets.size());
    for (std::size_t i = 0; i < m.sheets.size(); ++i) {
      EXPECT_EQ(m.sheets[i].label_a, reference.sheets[i].label_a) << "sheet " << i;
      EXPECT_EQ(m.sheets[i].label_b, reference.sheets[i].label_b) << "sheet " << i;
      EXPECT_DOUBLE_EQ(m.sheets[i].area, reference.sheets[i].area) << "sheet " << i;
    }
    EXPECT_EQ(m.curves.size(), reference.curves.size());
    EXPECT_EQ(m.vertices.size(), reference.vertices.size());
  }
}

}  // namespace
}  // namespace hexpen::core
