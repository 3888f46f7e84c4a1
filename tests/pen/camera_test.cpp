#include "pen/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hexpen::pen {
namespace {

TEST(Camera, RayThroughTheCentreHitsTheTarget) {
  Camera cam;
  cam.target = {50, 30, 20};
  cam.distance = 200;
  Ray r = cam.ray_through(400, 300, 800, 600);
  Eigen::Vector3d to_target = (cam.target - r.origin).normalized();
  EXPECT_NEAR(r.direction.dot(to_target), 1.0, 1e-9);
}

TEST(Camera, ProjectIsTheInverseOfRayThrough) {
  Camera cam;
  cam.yaw_deg = -40;
  cam.pitch_deg = 60;
  cam.aspect = 1.6;
  for (double px : {10.0, 400.0, 790.0})
    for (double py : {5.0, 250.0, 495.0}) {
      Ray r = cam.ray_through(px, py, 800, 500);
      Eigen::Vector3d p = cam.project(r.origin + 37.0 * r.direction, 800, 500);
      EXPECT_NEAR(p.x(), px, 1e-6);
      EXPECT_NEAR(p.y(), py, 1e-6);
    }
}

TEST(Camera, FitKeepsTheWholeBoxInView) {
  Camera cam;
  cam.aspect = 0.5;  // tall window: width limits the view
  Eigen::Vector3d lo(0, 0, 0), hi(100, 60, 40);
  cam.fit(lo, hi);
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d corner(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    Eigen::Vector3d p = cam.project(corner, 500, 1000);
    EXPECT_GE(p.x(), 0);
    EXPECT_LE(p.x(), 500);
    EXPECT_GE(p.y(), 0);
    EXPECT_LE(p.y(), 1000);
    EXPECT_GT(p.z(), 0);
    EXPECT_LT(p.z(), 1);
  }
}

TEST(Camera, PanMovesTheTargetWithTheCursor) {
  Camera cam;
  cam.fit({0, 0, 0}, {100, 60, 40});
  const Eigen::Vector3d point = cam.target;
  const Eigen::Vector3d before = cam.project(point, 800, 600);
  cam.pan(30, -20, 600);
  const Eigen::Vector3d after = cam.project(point, 800, 600);
  // The scene follows the cursor: a point at the target's depth moves by the drag.
  EXPECT_NEAR(after.x() - before.x(), 30, 0.5);
  EXPECT_NEAR(after.y() - before.y(), -20, 0.5);
}

TEST(Camera, OrbitTurnsAndKeepsThePitchShortOfThePoles) {
  Camera cam;
  cam.yaw_deg = 0, cam.pitch_deg = 0;
  cam.orbit(-100, 0);
  EXPECT_NEAR(cam.yaw_deg, 40, 1e-9);
  cam.orbit(0, 1000);
  EXPECT_NEAR(cam.pitch_deg, 89.9, 1e-9);
  cam.orbit(0, -10000);
  EXPECT_NEAR(cam.pitch_deg, -89.9, 1e-9);
}

TEST(Camera, ZoomDividesTheDistanceAndIgnoresNonsense) {
  Camera cam;
  cam.distance = 100;
  cam.zoom(2);
  EXPECT_DOUBLE_EQ(cam.distance, 50);
  cam.zoom(0);
  cam.zoom(-1);
  cam.zoom(std::nan(""));
  EXPECT_DOUBLE_EQ(cam.distance, 50);
}

}  // namespace
}  // namespace hexpen::pen
