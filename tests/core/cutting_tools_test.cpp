// Each cutting tool, through its journal command, on solids built in code.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "core/cad_io.hpp"
#include "core/pick.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

namespace fs = std::filesystem;

// A session holding the two-hole block (100 x 60 x 40, z hole at (25, 30), y hole at x = 75).
struct BlockSession {
  fs::path dir = fs::temp_directory_path() / ("hexpen_tools_" + std::to_string(::getpid()));
  Session session{"", dir.string()};
  BlockSession() {
    fs::create_directories(dir);
    export_step(make_two_hole_block(), (dir / "block.step").string());
    session.execute("import \"block.step\"");
  }
  ~BlockSession() { fs::remove_all(dir); }
  double volume() const { return session.model().summary().volume; }
};

const double kBlockVolume = 240000 - 10000 * std::numbers::pi;

TEST(CuttingTools, SweptPolylineCutsTheBlockBetweenTheHoles) {
  BlockSession b;
  // A bent stroke on the top face between the holes, swept down along the face's normal.
  b.session.execute("webcut volume 1 with sheet swept from polyline 50 5 40 48 30 40 52 55 40 along 0 0 -1");
  ASSERT_EQ(b.session.model().volumes().size(), 2u);
  EXPECT_NEAR(b.volume(), kBlockVolume, 1e-6 * kBlockVolume);
  EXPECT_EQ(b.session.model().topology().shared_surfaces, 2);  // the two segments of the sheet
}

TEST(CuttingTools, TheSweepDirectionOfAStrokeIsTheSurfaceNormalAtItsMidpoint) {
  BlockSession b;
  const auto& m = b.session.model();
  auto n = surface_normal_at(m, surface_nearest(m, {50, 30, 40}).id, {50, 30, 40});
  EXPECT_NEAR(n[2], 1, 1e-12);  // the top face points up, out of the block
  auto side = surface_normal_at(m, surface_nearest(m, {0, 30, 20}).id, {0, 30, 20});
  EXPECT_NEAR(side[0], -1, 1e-12);
  // Inside the z hole the outside of the material points at the hole's axis.
  auto hole = surface_normal_at(m, surface_nearest(m, {35, 30, 20}).id, {35, 30, 20});
  EXPECT_NEAR(hole[0], -1, 1e-9);
}

TEST(CuttingTools, ExtendedSurfaceCutsAlongItsPlane) {
  BlockSession b;
  b.session.execute("webcut volume 1 with plane xplane offset 50");
  // The cut face at x = 50, extended, cuts nothing more; the hole's side face does not either.
  const int cut_face = surface_nearest(b.session.model(), {50, 30, 20}).id;
  EXPECT_THROW(b.session.execute("webcut volume all with sheet extended from surface " + std::to_string(cut_face)),
               CommandError);
  // The block's front face (y = 0) extended cuts nothing, its plane only touches the volumes;
  // a face of the y hole's cylinder, extended, is the hole itself: nothing to cut either.
  const int front = surface_nearest(b.session.model(), {10, 0, 20}).id;
  EXPECT_THROW(b.session.execute("webcut volume 1 with sheet extended from surface " + std::to_string(front)),
               CommandError);
  EXPECT_EQ(b.session.model().volumes().size(), 2u);
}

TEST(CuttingTools, ExtendedSurfaceSplitsAnLShapedPart) {
  BlockSession b;
  // Cut off a slab z > 30 over x < 50, so that the top of the remaining step is an inner face.
  b.session.execute("webcut volume 1 with plane zplane offset 30");
  b.session.execute("webcut volume 2 with plane xplane offset 50");
  // Volume 1 is below z = 30. Extend its top face (z = 30) across everything: it cuts the
  // other pieces? They lie above it: it only touches them, so it must say so.
  const int step = surface_nearest(b.session.model(), {10, 10, 30}).id;
  ASSERT_GT(step, 0);
  EXPECT_THROW(b.session.execute("webcut volume all with sheet extended from surface " + std::to_string(step)),
               CommandError);
}

TEST(CuttingTools, RevolvedCurveCutsACylinderOfItsRadius) {
  BlockSession b;
  // The block's vertical edge at (0, 0) revolved about the z hole's axis (25, 30): a cylinder of
  // radius sqrt(25^2 + 30^2) that cuts the far corners off the block.
  const int edge = curve_nearest(b.session.model(), {0, 0, 20}).id;
  const int circle = curve_nearest(b.session.model(), {25, 20, 40}).id;
  ASSERT_TRUE(curve_is_periodic(b.session.model(), circle));
  ASSERT_FALSE(curve_is_periodic(b.session.model(), edge));
  b.session.execute("webcut volume 1 with sheet revolved from curve " + std::to_string(edge) + " about curve " +
                    std::to_string(circle));
  EXPECT_GE(b.session.model().volumes().size(), 2u);
  EXPECT_NEAR(b.volume(), kBlockVolume, 1e-6 * kBlockVolume);
  EXPECT_THROW(b.session.execute("webcut volume 1 with sheet revolved from curve " + std::to_string(edge) +
                                 " about curve " + std::to_string(edge)),
               CommandError);  // not circular: no axis
}

TEST(CuttingTools, RevolvedSurfaceCutsWithItsSolidOfRevolution) {
  BlockSession b;
  // A face at x = 50 over 40 < y < 60, off the z hole's axis (25, 30): revolved about it, a ring
  // of radii 26.9 to 39.1 that cuts the block. (A face whose plane passes the axis's foot would
  // make the ring tangent to it, which the splitter does not cut.)
  b.session.execute("webcut volume 1 with plane yplane offset 40");
  b.session.execute("webcut volume all with plane xplane offset 50");
  const auto before = b.session.model().volumes().size();
  const int face = surface_nearest(b.session.model(), {50, 50, 20}).id;
  const int circle = curve_nearest(b.session.model(), {25, 20, 40}).id;
  b.session.execute("webcut volume all with sheet revolved from surface " + std::to_string(face) +
                    " about curve " + std::to_string(circle));
  EXPECT_GT(b.session.model().volumes().size(), before);
  EXPECT_NEAR(b.volume(), kBlockVolume, 1e-6 * kBlockVolume);
}

TEST(CuttingTools, LoftThroughTwoPolylinesCutsABrick) {
  Session s;
  s.execute("brick x 10");
  s.execute("webcut volume 1 with loft polyline -6 0 -6 6 0 -6 polyline -6 2 6 6 2 6");
  ASSERT_EQ(s.model().volumes().size(), 2u);
  EXPECT_NEAR(s.model().summary().volume, 1000, 1e-6);
  auto v = s.model().volumes();
  EXPECT_NEAR(v[0].volume + v[1].volume, 1000, 1e-6);
  // The plane y = (z + 6) / 6 leaves 10 x (10 + 50) = 600 below it and 400 above.
  EXPECT_NEAR(std::min(v[0].volume, v[1].volume), 400, 1e-3);
}

TEST(CuttingTools, LoopAndSweepAlongSayWhyTheyCannotCut) {
  BlockSession b;
  const int top_circle = curve_nearest(b.session.model(), {25, 20, 40}).id;
  const int far_edge = curve_nearest(b.session.model(), {100, 60, 20}).id;
  try {
    b.session.execute("webcut volume 1 with loop curve " + std::to_string(top_circle) + " " + std::to_string(far_edge));
    FAIL();
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("do not form one closed loop"), std::string::npos) << e.what();
  }
  // The hole's rim alone is a closed loop; the disk it bounds lies in the hole: no cut.
  EXPECT_THROW(b.session.execute("webcut volume 1 with loop curve " + std::to_string(top_circle)), CommandError);
  const int top = surface_nearest(b.session.model(), {60, 30, 40}).id;
  EXPECT_THROW(b.session.execute("webcut volume 1 with sweep surface " + std::to_string(top) + " along curve 999"),
               CommandError);  // no such curve
  EXPECT_EQ(b.session.model().volumes().size(), 1u);
}

TEST(CuttingTools, ParseErrorsSayWhatWasExpected) {
  Session s;
  s.execute("brick x 10");
  for (const char* bad : {"webcut volume 1 with sheet swept from polyline 0 0 0 along 0 0 1",
                          "webcut volume 1 with sheet swept from polyline 0 0 0 1 1 1 along 0 0",
                          "webcut volume 1 with loft polyline 0 0 0 1 1 1",
                          "webcut volume 1 with sheet revolved from curve 1 about",
                          "webcut volume 1 with loop curve", "webcut volume 1 with sheet bent"})
    EXPECT_THROW(s.execute(bad), CommandError) << bad;
  // A stroke drawn across itself sweeps into a sheet that intersects itself.
  try {
    s.execute("webcut volume 1 with sheet swept from polyline 0 -4 5 0 4 5 3 0 5 -3 0 5 along 0 0 -1");
    ADD_FAILURE() << "accepted a self-intersecting sheet";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("intersects itself"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.model().volumes().size(), 1u);
  // A sweep along the stroke itself has no area.
  EXPECT_THROW(s.execute("webcut volume 1 with sheet swept from polyline 0 0 0 0 0 1 along 0 0 1"), CommandError);
}

}  // namespace
}  // namespace hexpen::core
