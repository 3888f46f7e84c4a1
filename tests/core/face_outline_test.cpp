#include "core/face_outline.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <gtest/gtest.h>

#include <algorithm>

namespace hexpen::core {
namespace {

// A 4 x 1 rectangle whose bottom side is two edges, split at x = 1 (a neighbour's vertex).
TopoDS_Face split_rectangle() {
  BRepBuilderAPI_MakePolygon outline;
  for (const gp_Pnt& p : {gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0), gp_Pnt(4, 0, 0), gp_Pnt(4, 1, 0), gp_Pnt(0, 1, 0)}) outline.Add(p);
  outline.Close();
  return BRepBuilderAPI_MakeFace(outline.Wire()).Face();
}

TEST(FaceOutline, WalksTheWireWithEachSegmentsEdge) {
  const auto outline = face_outline(split_rectangle(), Intervals(0.5));
  ASSERT_TRUE(outline);
  // 2 + 6 intervals along the bottom, 2 up, 8 back, 2 down.
  EXPECT_EQ(outline->points.size(), 20u);
  EXPECT_EQ(outline->segment_edge.size(), outline->points.size());
  EXPECT_EQ(outline->joints.size(), 5u);
}

TEST(FaceOutline, ASideRunningOnStraightThroughAVertexIsOneSide) {
  const auto outline = face_outline(split_rectangle(), Intervals(0.5));
  ASSERT_TRUE(outline);
  const auto corners = outline_corners(*outline);
  ASSERT_EQ(corners.size(), 4u);  // not the vertex at x = 1
  const auto sides = outline_sides(*outline, corners);
  ASSERT_EQ(sides.size(), 4u);
  std::vector<std::size_t> lengths;
  for (const auto& side : sides) lengths.push_back(side.size() - 1);
  std::sort(lengths.begin(), lengths.end());
  EXPECT_EQ(lengths, (std::vector<std::size_t>{2, 2, 8, 8}));  // the split bottom's 2 + 6 together
  for (const auto& side : sides) EXPECT_EQ(side.back(), sides[(&side - sides.data() + 1) % 4].front());
}

}  // namespace
}  // namespace hexpen::core
