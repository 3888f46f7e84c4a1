#include "core/smart_cut.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/cad_io.hpp"
#include "core/pick.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

using K = PickedEntity::Kind;

class SmartCut : public ::testing::Test {
 protected:
  Model block = make_two_hole_block();
  int front = surface_nearest(block, {10, 0, 20}).id;         // a planar surface
  int top_rim = curve_nearest(block, {25, 20, 40}).id;        // the z hole's rim: periodic
  int corner_edge = curve_nearest(block, {0, 0, 20}).id;      // a straight curve
  VolumeSelection one{{1}};
};

TEST_F(SmartCut, OneSurfaceIsExtended) {
  EXPECT_EQ(choose_cut(block, one, {{K::Surface, front}}),
            "webcut volume 1 with sheet extended from surface " + std::to_string(front));
}

TEST_F(SmartCut, ASurfaceAndAPeriodicCurveRevolve) {
  EXPECT_EQ(choose_cut(block, {}, {{K::Surface, front}, {K::Curve, top_rim}}),
            "webcut volume all with sheet revolved from surface " + std::to_string(front) + " about curve " +
                std::to_string(top_rim));
}

TEST_F(SmartCut, ACurveAndAPeriodicCurveRevolveTheCurveInEitherOrder) {
  const std::string expected = "webcut volume 1 with sheet revolved from curve " + std::to_string(corner_edge) +
                               " about curve " + std::to_string(top_rim);
  EXPECT_EQ(choose_cut(block, one, {{K::Curve, corner_edge}, {K::Curve, top_rim}}), expected);
  EXPECT_EQ(choose_cut(block, one, {{K::Curve, top_rim}, {K::Curve, corner_edge}}), expected);
}

TEST_F(SmartCut, ASurfaceAndACurveSweep) {
  EXPECT_EQ(choose_cut(block, one, {{K::Surface, front}, {K::Curve, corner_edge}}),
            "webcut volume 1 with sweep surface " + std::to_string(front) + " along curve " +
                std::to_string(corner_edge));
}

TEST_F(SmartCut, AClosedLoopOfCurvesIsFilled) {
  EXPECT_EQ(choose_cut(block, one, {{K::Curve, top_rim}}), "webcut volume 1 with loop curve " + std::to_string(top_rim));
}

TEST_F(SmartCut, SaysWhyNothingFits) {
  auto why = [&](std::vector<PickedEntity> picks) {
    try {
      choose_cut(block, one, picks);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("chose something");
  };
  EXPECT_EQ(why({}), "nothing picked");
  EXPECT_EQ(why({{K::Surface, front}, {K::Surface, front + 1}}),
            "more than one surface picked: pick one surface, with at most one curve");
  EXPECT_EQ(why({{K::Curve, corner_edge}}), "the picked curves do not form one closed loop");
  EXPECT_EQ(why({{K::Surface, front}, {K::Curve, corner_edge}, {K::Curve, top_rim}}),
            "no cutting operation takes one surface and 2 curves");
}

TEST_F(SmartCut, TheChosenCommandRunsInASession) {
  auto dir = std::filesystem::temp_directory_path() / ("hexpen_smart_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  export_step(block, (dir / "b.step").string());
  Session s("", dir.string());
  s.execute("import \"b.step\"");
  s.execute(choose_cut(s.model(), one, {{K::Curve, corner_edge}, {K::Curve, top_rim}}));
  EXPECT_GE(s.model().volumes().size(), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexpen::core
