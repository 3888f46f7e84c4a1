// The pen-UI paper's path, headless: a stroke on the screen becomes rays through the camera,
// a polyline on the model's surface, and a sheet swept along that surface's normal that cuts.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/cad_io.hpp"
#include "core/pick.hpp"
#include "core/ray_cast.hpp"
#include "core/session.hpp"
#include "core/tessellate.hpp"
#include "core/two_hole_block.hpp"
#include "pen/camera.hpp"

namespace hexpen {
namespace {

TEST(DrawOnModel, AStrokeAcrossTheTopFaceBetweenTheHolesCutsTheBlockInTwo) {
  auto dir = std::filesystem::temp_directory_path() / ("hexpen_draw_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  core::export_step(core::make_two_hole_block(), (dir / "block.step").string());
  core::Session session("", dir.string());
  session.execute("import \"block.step\"");
  const core::TriangleMesh mesh = core::tessellate(session.model());

  // Looking straight down at the block: screen x is model x, screen y is model -y.
  pen::Camera cam;
  cam.yaw_deg = 0;
  cam.pitch_deg = 89.9;
  cam.aspect = 1;
  cam.fit({0, 0, 0}, {100, 60, 40});
  const int w = 600, h = 600;
  // A slightly wavy stroke from the front edge to the back edge through x = 50 on screen.
  Eigen::Vector3d front = cam.project({50, -5, 40}, w, h), back = cam.project({50, 65, 40}, w, h);
  std::vector<std::pair<core::Point3, core::Point3>> rays;
  for (int i = 0; i <= 40; ++i) {
    double t = i / 40.0;
    double px = front.x() + t * (back.x() - front.x()) + 2 * std::sin(t * 6), py = front.y() + t * (back.y() - front.y());
    pen::Ray r = cam.ray_through(px, py, w, h);
    rays.push_back({{r.origin.x(), r.origin.y(), r.origin.z()}, {r.direction.x(), r.direction.y(), r.direction.z()}});
  }
  core::ProjectedStroke stroke = core::project_stroke(mesh, rays);
  EXPECT_EQ(stroke.surface, core::surface_nearest(session.model(), {60, 30, 40}).id);  // the top face
  EXPECT_GT(stroke.missed, 0u);  // the ends run off the block
  for (const auto& p : stroke.points) EXPECT_NEAR(p[2], 40, 1e-3);

  // Sweep along the top face's normal at the midpoint (downwards into the block).
  const auto mid = stroke.points[stroke.points.size() / 2];
  auto n = core::surface_normal_at(session.model(), stroke.surface, mid);
  std::string cmd = "webcut volume 1 with sheet swept from polyline";
  // The beautifier would make this a line; two points of it are enough here.
  for (const auto& p : {stroke.points.front(), stroke.points.back()})
    for (double c : p) cmd += " " + std::to_string(c);
  cmd += " along " + std::to_string(-n[0]) + " " + std::to_string(-n[1]) + " " + std::to_string(-n[2]);
  session.execute(cmd);
  ASSERT_EQ(session.model().volumes().size(), 2u);
  EXPECT_EQ(session.model().topology().shared_surfaces, 1);
  std::filesystem::remove_all(dir);
}

TEST(DrawOnModel, AStrokeOffTheModelSaysSo) {
  const core::TriangleMesh mesh = core::tessellate(core::make_two_hole_block());
  std::vector<std::pair<core::Point3, core::Point3>> rays = {{{500, 500, 500}, {0, 0, 1}}};
  EXPECT_THROW(core::project_stroke(mesh, rays), core::ModelError);
  EXPECT_FALSE(core::ray_cast(mesh, {50, 30, 100}, {0, 0, 1}));   // pointing away
  auto hit = core::ray_cast(mesh, {50, 30, 100}, {0, 0, -1});     // straight down onto the top
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point[2], 40, 1e-4);
  auto through_hole = core::ray_cast(mesh, {25, 30, 100}, {0, 0, -1});  // down the z hole
  EXPECT_FALSE(through_hole);
}

}  // namespace
}  // namespace hexpen
