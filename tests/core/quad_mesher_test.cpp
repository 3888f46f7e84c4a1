#include "core/quad_mesher.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>
#include <gp_Circ.hxx>
#include <gtest/gtest.h>

#include <map>

#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

// A 40 x 30 plate face in the xy plane with a round hole of radius 6 off its centre.
TopoDS_Face plate_with_hole() {
  BRepBuilderAPI_MakeFace plate(gp_Pln(gp::XOY()), 0, 40, 0, 30);
  const gp_Circ hole(gp_Ax2(gp_Pnt(16, 14, 0), gp::DZ()), 6);
  const TopoDS_Wire wire = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(hole));
  plate.Add(TopoDS::Wire(wire.Reversed()));
  return plate.Face();
}

double distance_to(const TopoDS_Edge& e, const MeshPoint& p) {
  BRepExtrema_DistShapeShape d(e, BRepBuilderAPI_MakeVertex(gp_Pnt(p[0], p[1], p[2])));
  return d.Value();
}

void expect_valid(const QuadMesh& m, const TopoDS_Face& face, double size) {
  // Every edge of the face is split into exactly edge_intervals segments, all on the edge.
  std::map<const TopoDS_TShape*, int> segments;
  for (const auto& s : m.boundary) {
    ++segments[s.edge.TShape().get()];
    EXPECT_LT(distance_to(s.edge, m.nodes[s.a]), 1e-6);
    EXPECT_LT(distance_to(s.edge, m.nodes[s.b]), 1e-6);
  }
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
    EXPECT_EQ(segments[ex.Current().TShape().get()], edge_intervals(TopoDS::Edge(ex.Current()), size));
  auto quads = m.quads;
  orient_planar_quads(m.nodes, quads, {0, 0, 1});
  EXPECT_GT(planar_quad_quality(m.nodes, quads, {0, 0, 1}).min, 0) << "no quad turned over or flat";
}

TEST(EdgeIntervals, FollowTheLengthAndAtLeastOnePerThirtyDegreesOfTurning) {
  EXPECT_EQ(edge_intervals(10.0, 1), 10);
  EXPECT_EQ(edge_intervals(0.1, 1), 2);
  EXPECT_EQ(edge_intervals(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge(), 1), 10);
  const gp_Circ unit(gp_Ax2(gp::Origin(), gp::DZ()), 1);
  EXPECT_EQ(edge_intervals(BRepBuilderAPI_MakeEdge(unit).Edge(), 10), 12);             // a small hole
  EXPECT_EQ(edge_intervals(BRepBuilderAPI_MakeEdge(unit, 0, M_PI).Edge(), 10), 6);     // half of one
  EXPECT_EQ(edge_intervals(BRepBuilderAPI_MakeEdge(unit).Edge(), 0.1), 62);            // by length
}

TEST(QuadMeshFace, GmshGivesQuadsWithEachEdgeSplitIntoItsIntervals) {
  const auto face = plate_with_hole();
  const auto m = quad_mesh_face(face, 2, "plate");
  EXPECT_FALSE(m.subdivided);
  expect_valid(m, face, 2);
}

TEST(QuadMeshFace, SubdividedMeshKeepsTheIntervalsAndHasFewerIrregularNodes) {
  const auto face = plate_with_hole();
  const auto plain = quad_mesh_face(face, 2, "plate");
  const auto split = quad_mesh_face(face, 2, "plate", true);
  ASSERT_TRUE(split.subdivided);
  expect_valid(split, face, 2);
  // Interior nodes not of valence 4, as a share of interior nodes.
  auto irregular = [](const QuadMesh& m) {
    std::vector<int> valence(m.nodes.size(), 0);
    std::vector<bool> on_boundary(m.nodes.size(), false);
    for (const auto& s : m.boundary) on_boundary[s.a] = on_boundary[s.b] = true;
    for (const auto& q : m.quads)
      for (int n : q) ++valence[n];
    int odd = 0, inner = 0;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!on_boundary[i] && valence[i] > 0) ++inner, odd += valence[i] != 4;
    return double(odd) / inner;
  };
  EXPECT_LT(irregular(split), 0.75 * irregular(plain));  // measured 11 % against 18 %
}

TEST(QuadMeshFace, ACurveTooShortToHalveLeavesTheFaceUnsplit) {
  // A 40 x 6 strip at size 4: its short sides get 2 intervals, halved a single segment.
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY()), 0, 40, 0, 6).Face();
  const auto m = quad_mesh_face(face, 4, "strip", true);
  EXPECT_FALSE(m.subdivided);
  expect_valid(m, face, 4);
}

}  // namespace
}  // namespace hexpen::core
