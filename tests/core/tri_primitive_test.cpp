#include "core/tri_primitive.hpp"

#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>
#include <set>

#include "core/interval_assignment.hpp"
#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

// A triangle in the plane z = 0: a right angle at (0, 0), legs `a` along x and `b` along y.
TopoDS_Face right_triangle(double a, double b) {
  return BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakePolygon(gp_Pnt(0, 0, 0), gp_Pnt(a, 0, 0), gp_Pnt(0, b, 0), true).Wire(), true).Face();
}

// Its edges, shortest first: the two legs, then the hypotenuse.
std::vector<TopoDS_Edge> edges_by_length(const TopoDS_Face& f) {
  std::vector<std::pair<double, TopoDS_Edge>> by;
  for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
    const auto e = TopoDS::Edge(ex.Current());
    by.emplace_back(BRep_Tool::Pnt(TopExp::FirstVertex(e)).Distance(BRep_Tool::Pnt(TopExp::LastVertex(e))), e);
  }
  std::stable_sort(by.begin(), by.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<TopoDS_Edge> out;
  for (const auto& [length, e] : by) out.push_back(e);
  return out;
}

TEST(TriPrimitiveFaceMesh, GivesEachCornerOnePatchOfQuads) {
  // A right isosceles triangle of legs 2 at size 0.5: 4, 4 and 6 intervals, three mapped patches
  // meeting at one node inside, each 45 degree corner in one quad of about 45 degrees (sin 45 =
  // 0.707), none much worse.
  const auto face = right_triangle(2, 2);
  const auto m = tri_primitive_face_mesh(face, Intervals(0.5));
  ASSERT_TRUE(m.has_value());
  std::set<int> on_boundary;
  for (const auto& seg : m->boundary) on_boundary.insert(seg.a), on_boundary.insert(seg.b);
  EXPECT_EQ(on_boundary.size(), 4u + 4u + 6u);
  // Each edge is split where half the boundary's 14 intervals are reached from the corner
  // opposite: into 3 + 1 (legs) and 3 + 3 (hypotenuse); the patches are 3 x 3, 3 x 1 and 1 x 3.
  EXPECT_EQ(m->quads.size(), 9u + 3u + 3u);
  const auto q = planar_quad_quality(m->nodes, m->quads, {0, 0, 1});
  EXPECT_GT(q.min, 0.7);
  EXPECT_GT(q.mean, 0.78);
}

TEST(TriPrimitiveFaceMesh, TakesASideOfTwoEdgesMeetingStraightOn) {
  // The same triangle with a vertex halfway along its hypotenuse (a neighbour's, imprinted):
  // four edges, three corners; the hypotenuse's two edges are one side.
  const auto face = BRepBuilderAPI_MakeFace(
      BRepBuilderAPI_MakePolygon(gp_Pnt(0, 0, 0), gp_Pnt(2, 0, 0), gp_Pnt(1, 1, 0), gp_Pnt(0, 2, 0), true).Wire(), true).Face();
  const auto m = tri_primitive_face_mesh(face, Intervals(0.5));
  ASSERT_TRUE(m.has_value());
  EXPECT_GT(planar_quad_quality(m->nodes, m->quads, {0, 0, 1}).min, 0.7);
  std::set<int> on_boundary;
  for (const auto& seg : m->boundary) on_boundary.insert(seg.a), on_boundary.insert(seg.b);
  EXPECT_EQ(on_boundary.size(), 4u + 4u + 2u + 2u);  // the hypotenuse's halves, 1.41 long: 2 each
}

TEST(TriPrimitiveFaceMesh, RefusesCountsThatDoNotSplitIntoThreePatches) {
  // One edge with as many intervals as the other two together: its patch would have no width.
  const auto face = right_triangle(2, 2);
  Intervals intervals(0.5);
  const auto edges = edges_by_length(face);
  ASSERT_EQ(edges.size(), 3u);
  intervals.set(edges[0], 2);
  intervals.set(edges[1], 2);
  intervals.set(edges[2], 4);  // the hypotenuse
  EXPECT_FALSE(tri_primitive_face_mesh(face, intervals).has_value());
  // A face of four edges is not a triangle.
  const auto square = BRepBuilderAPI_MakeFace(
      BRepBuilderAPI_MakePolygon(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0), gp_Pnt(1, 1, 0), gp_Pnt(0, 1, 0), true).Wire(), true).Face();
  EXPECT_FALSE(tri_primitive_face_mesh(square, Intervals(0.25)).has_value());
}

}  // namespace
}  // namespace hexpen::core
