#include "pen/pick_entity.hpp"

#include <gtest/gtest.h>

#include "core/session.hpp"
#include "core/tessellate.hpp"

namespace hexpen::pen {
namespace {

struct Brick {
  core::TriangleMesh mesh;
  Camera camera = framed_view("iso", {-5, -5, -5}, {5, 5, 5}, 800.0 / 600);
  Brick() {
    core::Session s;
    s.execute("brick x 10 y 10 z 10");  // centred at the origin
    mesh = core::tessellate(s.model());
  }
  Eigen::Vector3d pixel(double x, double y, double z) const { return camera.project({x, y, z}, 800, 600); }
  std::optional<PickedEntity> pick(const Eigen::Vector3d& p, double dx = 0, double dy = 0) const {
    return pick_entity(mesh, camera, 800, 600, p.x() + dx, p.y() + dy);
  }
};

int vertex_at(const core::TriangleMesh& mesh, float x, float y, float z) {
  for (const auto& v : mesh.vertices)
    if (v.point == std::array{x, y, z}) return v.vertex_id;
  return 0;
}

TEST(PickEntity, AVisibleCornerIsPickedAsItsVertexWithinTheTolerance) {
  const Brick b;
  ASSERT_EQ(b.mesh.vertices.size(), 8u);
  const int corner = vertex_at(b.mesh, 5, -5, 5);  // the corner nearest the iso eye (+x, -y, +z)
  const auto picked = b.pick(b.pixel(5, -5, 5), 3, -2);
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->kind, "vertex");
  EXPECT_EQ(picked->id, corner);
  EXPECT_NEAR(picked->distance_px, std::hypot(3, 2), 0.01);
}

TEST(PickEntity, AnEdgesMiddleIsItsCurveAndAFacesMiddleItsSurface) {
  const Brick b;
  const auto edge = b.pick(b.pixel(5, -5, 0));  // the vertical edge nearest the eye
  ASSERT_TRUE(edge);
  EXPECT_EQ(edge->kind, "curve");
  const auto face = b.pick(b.pixel(0, 0, 5));  // the top face's centre
  ASSERT_TRUE(face);
  EXPECT_EQ(face->kind, "surface");
  const auto again = b.pick(b.pixel(0, 0, 5), 1, 1);
  EXPECT_EQ(again->id, face->id);
}

TEST(PickEntity, AHiddenCornerIsNotPickedAndEmptySpaceIsNothing) {
  const Brick b;
  // The far corner projects inside the silhouette, behind the front faces.
  const auto behind = b.pick(b.pixel(-5, 5, -5));
  ASSERT_TRUE(behind);
  EXPECT_NE(behind->kind, "vertex");
  EXPECT_FALSE(pick_entity(b.mesh, b.camera, 800, 600, 2, 2));  // a window corner
  EXPECT_FALSE(pick_entity(b.mesh, b.camera, 800, 600, std::nan(""), 2));
}

}  // namespace
}  // namespace hexpen::pen
