#include "core/submap.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

TopoDS_Face polygon_face(const std::vector<std::pair<double, double>>& corners) {
  BRepBuilderAPI_MakePolygon outline;
  for (const auto& [x, y] : corners) outline.Add(gp_Pnt(x, y, 0));
  outline.Close();
  return BRepBuilderAPI_MakeFace(outline.Wire()).Face();
}

TEST(SubmapFaceMesh, GridsATShapeIntoSquares) {
  // A T: a 30 x 10 bar on a 10 x 20 stem, 8 corners (6 ends, 2 corners).
  const auto face = polygon_face({{10, 0}, {20, 0}, {20, 20}, {30, 20}, {30, 30}, {0, 30}, {0, 20}, {10, 20}});
  const auto m = submap_face_mesh(face, 2.5);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->quads.size(), std::size_t(500 / 6.25));  // its area in 2.5 mm cells
  const auto q = planar_quad_quality(m->nodes, m->quads, {0, 0, 1});
  EXPECT_NEAR(q.min, 1, 1e-9);
  // The boundary: each edge in its intervals (perimeter 120 / 2.5).
  EXPECT_EQ(m->boundary.size(), 48u);
}

TEST(SubmapFaceMesh, RefusesWhatIsNoGridRegion) {
  EXPECT_FALSE(submap_face_mesh(polygon_face({{0, 0}, {30, 0}, {15, 25}}), 2.5)) << "a triangle's corners are 60 degrees";
  // Steps that do not balance: the two 7.5 mm sides get 4 intervals each (2 x round(1.5)), the
  // 15 mm side opposite them 6.
  EXPECT_FALSE(submap_face_mesh(polygon_face({{0, 0}, {15, 0}, {15, 7.5}, {7.5, 7.5}, {7.5, 15}, {0, 15}}), 2.5));
  BRepBuilderAPI_MakeFace holed(gp_Pln(gp::XOY()), 0, 40, 0, 30);
  holed.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(20, 15, 0), gp::DZ()), 5))).Wire().Reversed()));
  EXPECT_FALSE(submap_face_mesh(holed.Face(), 2.5)) << "a hole";
}

TEST(SubmapFaceMesh, AStripsInnerRowFollowsTheNodesOfItsLongSides) {
  // A 3 x 0.05 strip whose long sides have their nodes unevenly placed, alike (as a sweep
  // carries a neighbour's cut onto them): 4 intervals over the first 1.1, 8 over the rest. The
  // inner row between them follows them; halfway to its points spaced evenly along the strip,
  // it sheared the cells (0.447).
  const auto face = polygon_face({{0, 0}, {3, 0}, {3, 0.05}, {0, 0.05}});
  Intervals intervals(0.025);
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    const gp_Pnt a = BRep_Tool::Pnt(TopExp::FirstVertex(e)), b = BRep_Tool::Pnt(TopExp::LastVertex(e));
    if (a.Distance(b) < 1) continue;  // the short ends: 2 intervals by the size
    intervals.set(e, 12);
    std::vector<gp_Pnt> nodes;  // from the edge's first vertex
    for (int k = 0; k <= 12; ++k) nodes.emplace_back(k <= 4 ? 1.1 * k / 4 : 1.1 + 1.9 * (k - 4) / 8, a.Y(), 0);
    if (a.X() > b.X()) std::reverse(nodes.begin(), nodes.end());
    intervals.place(e, nodes);
  }
  const auto m = submap_face_mesh(face, intervals);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->quads.size(), 24u);
  EXPECT_GT(planar_quad_quality(m->nodes, m->quads, {0, 0, 1}).min, 0.99);
}

}  // namespace
}  // namespace hexpen::core
