#include "core/tessellate.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <set>

#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

// Divergence theorem: the signed volume of a closed, outward-oriented triangulation.
double enclosed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d a(mesh.positions[t[0]][0], mesh.positions[t[0]][1], mesh.positions[t[0]][2]);
    Eigen::Vector3d b(mesh.positions[t[1]][0], mesh.positions[t[1]][1], mesh.positions[t[1]][2]);
    Eigen::Vector3d c(mesh.positions[t[2]][0], mesh.positions[t[2]][1], mesh.positions[t[2]][2]);
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

TEST(Tessellate, CoversEverySurfaceWithOutwardTriangles) {
  Model model = make_two_hole_block();
  TriangleMesh mesh = tessellate(model, 0.05);
  ASSERT_FALSE(mesh.triangles.empty());
  std::set<int> surfaces(mesh.triangle_surface.begin(), mesh.triangle_surface.end());
  EXPECT_EQ(static_cast<int>(surfaces.size()), model.summary().surfaces);
  // Chordal error of 0.05 mm on the holes keeps the volume within 0.1 %.
  EXPECT_NEAR(enclosed_volume(mesh), model.summary().volume, 1e-3 * model.summary().volume);
}

TEST(Tessellate, GivesNothingForAnEmptyModel) {
  EXPECT_TRUE(tessellate(Model()).triangles.empty());
}

}  // namespace
}  // namespace hexpen::core
