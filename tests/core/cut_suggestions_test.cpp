// Ideal cutting positions at M-junctions, and the cuts suggested there, on solids built in code.
#include "core/cut_suggestions.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <gtest/gtest.h>

#include <set>
#include <unistd.h>

#include <filesystem>

#include "core/cad_io.hpp"
#include "core/command.hpp"
#include "core/model_impl.hpp"
#include "core/session.hpp"
#include "core/sweep_mesher.hpp"
#include "core/two_hole_block.hpp"

namespace hexpen::core {
namespace {

namespace fs = std::filesystem;

// Arms 4 long and 1 thick, 3 deep: the concave curve runs along z at (1, 1).
Model l_block() {
  BRepBuilderAPI_MakePolygon profile;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}}) profile.Add(gp_Pnt(x, y, 0));
  profile.Close();
  return model_from_shape(BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(0, 0, 3)).Shape());
}

TEST(CutSuggestions, TheLBlockIsCutAtItsConcaveCurveSquareToTheOppositeFace) {
  const Model model = l_block();
  const auto m = medial_object(model, 1);
  // The arms are two sweepable groups; the junction between them is the one M-junction, at
  // (j, j) with j = (2 - sqrt 2) t, touching the two outer faces and the concave curve.
  ASSERT_EQ(m.groups.size(), 2u);
  ASSERT_EQ(m.junctions.size(), 1u);
  EXPECT_EQ(m.junctions[0].kind, 'M');
  const auto& junction = m.curves[m.junctions[0].curve];
  // Its balls end about h short of the end faces, where they stop being inscribed: over twelve
  // samplings the curve came out 0 to 0.12 short of its length (h = 0.125).
  EXPECT_NEAR(junction.length, 3 - 2 * (2 - std::sqrt(2.0)), 2 * m.spacing);
  for (const auto& p : junction.polyline) EXPECT_NEAR(p[0], 2 - std::sqrt(2.0), 0.05);

  const auto cuts = suggest_cuts(model, m);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].groups, (std::vector<int>{1, 2}));
  ASSERT_EQ(cuts[0].sites.size(), 3u);
  int on_curve = 0;
  for (const auto& site : cuts[0].sites)
    if (site.entity.rfind("curve ", 0) == 0) {
      ++on_curve;
      for (const auto& p : site.points) EXPECT_NEAR(std::hypot(p[0] - 1, p[1] - 1), 0, 0.01);
    }
  EXPECT_EQ(on_curve, 1);
  // The two faces meeting at the concave curve, extended: x = 1 or y = 1.
  ASSERT_EQ(cuts[0].commands.size(), 2u);
  for (const auto& c : cuts[0].commands) EXPECT_EQ(c.rfind("webcut volume 1 with sheet extended from surface ", 0), 0u) << c;

  // Either cut leaves two sweepable volumes.
  const fs::path dir = fs::temp_directory_path() / ("hexpen_cuts_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  export_step(model, (dir / "l.step").string());
  for (const auto& command : cuts[0].commands) {
    Session session("", dir.string());
    session.execute("import \"l.step\"");
    session.execute(command);
    ASSERT_EQ(session.model().volumes().size(), 2u) << command;
    for (int v : session.model().volume_ids()) EXPECT_TRUE(sweep_verdict(session.model(), v).sweepable) << command;
  }
  fs::remove_all(dir);
}

TEST(CutSuggestions, TheTwoHoleBlockIsCutBetweenItsHolesAndThroughTheTouchingSitesAroundOne) {
  const Model model = make_two_hole_block();
  const auto m = medial_object(model, 1);
  const auto cuts = suggest_cuts(model, m);
  ASSERT_FALSE(cuts.empty());
  const fs::path dir = fs::temp_directory_path() / ("hexpen_cuts_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  export_step(model, (dir / "block.step").string());
  int cutting = 0, commands = 0;
  // Between the holes, along the sheet between them: about x = 50, where the part swept along
  // the z hole meets the part swept along the y hole.
  const auto between = std::find_if(cuts.begin(), cuts.end(), [](const auto& c) { return c.kind == "separating_sheet"; });
  ASSERT_NE(between, cuts.end());
  ASSERT_EQ(between->commands.size(), 1u);
  const auto plane = std::get<WebcutPlaneCommand>(parse_command(between->commands[0])).plane;
  EXPECT_NEAR(std::abs(plane.normal[0]), 1, 1e-9);  // parallel to both holes' axes
  EXPECT_NEAR(plane.point[0], 50, 3);
  {
    Session session("", dir.string());
    session.execute("import \"block.step\"");
    session.execute(between->commands[0]);
    ASSERT_EQ(session.model().volumes().size(), 2u);
    for (int v : session.model().volume_ids()) EXPECT_TRUE(sweep_verdict(session.model(), v).sweepable) << v;
  }
  for (const auto& cut : cuts) {
    for (const auto& site : cut.sites) EXPECT_EQ(site.entity.rfind("surface ", 0), 0u);  // the block has no concave curve
    for (const auto& command : cut.commands) {
      Session session("", dir.string());
      session.execute("import \"block.step\"");
      ++commands;
      try {
        session.execute(command);
        cutting += session.model().volumes().size() >= 2;
      } catch (const CommandError& e) {
        ADD_FAILURE() << command << ": " << e.what();
      }
    }
  }
  EXPECT_EQ(cutting, commands);
  fs::remove_all(dir);
}

TEST(CutSuggestions, TheTwoHoleBlockIsTwoRegionsRoundItsHolesWithTheCutBetweenThemFirst) {
  const Model model = make_two_hole_block();
  const auto m = medial_object(model, 1);
  // Round each hole, its sheets to the block's sides are one region swept along its axis, from
  // one of the hole's ends to the other; the sheet between the holes is a third group.
  std::vector<const MedialGroup*> regions;
  for (const auto& g : m.groups)
    if (g.round_a_feature) regions.push_back(&g);
  ASSERT_EQ(regions.size(), 2u);
  ASSERT_EQ(m.groups.size(), 3u);
  std::set<int> axes;
  for (const auto* g : regions) {
    EXPECT_EQ(g->sheets.size(), 3u);
    ASSERT_EQ(g->source_faces.size(), 1u);
    ASSERT_EQ(g->target_faces.size(), 1u);
    for (int k = 0; k < 3; ++k)
      if (std::abs(g->sweep_direction[k]) > 1 - 1e-9) axes.insert(k);
  }
  EXPECT_EQ(axes, (std::set<int>{1, 2}));  // the holes run along y and z
  const auto cuts = suggest_cuts(model, m);
  ASSERT_FALSE(cuts.empty());
  EXPECT_EQ(cuts.front().kind, "separating_sheet");
}

TEST(CutSuggestions, ABoxHasNothingToCut) {
  const Model model = model_from_shape(BRepPrimAPI_MakeBox(4, 3, 1).Shape());
  const auto m = medial_object(model, 1);
  EXPECT_TRUE(m.junctions.empty());
  EXPECT_TRUE(suggest_cuts(model, m).empty());
}

}  // namespace
}  // namespace hexpen::core
