#include "core/ring_mesh.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

const gp_Circ kHole(gp_Ax2(gp_Pnt(20, 15, 0), gp::DZ()), 5);

// A 40 x 30 plate with a round hole of radius 5 in its middle, the hole one closed circle or two
// half circles (as STEP files often give it).
TopoDS_Face plate_with_hole(bool two_halves) {
  BRepBuilderAPI_MakeFace plate(gp_Pln(gp::XOY()), 0, 40, 0, 30);
  BRepBuilderAPI_MakeWire hole;
  if (two_halves) {
    hole.Add(BRepBuilderAPI_MakeEdge(kHole, 0, M_PI).Edge());
    hole.Add(BRepBuilderAPI_MakeEdge(kHole, M_PI, 2 * M_PI).Edge());
  } else {
    hole.Add(BRepBuilderAPI_MakeEdge(kHole).Edge());
  }
  plate.Add(TopoDS::Wire(hole.Wire().Reversed()));
  return plate.Face();
}

double distance_to(const TopoDS_Edge& edge, const MeshPoint& p) {
  double first, last;
  const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
  GeomAPI_ProjectPointOnCurve foot(gp_Pnt(p[0], p[1], p[2]), curve, first, last);
  double d = std::min(curve->Value(first).Distance(gp_Pnt(p[0], p[1], p[2])), curve->Value(last).Distance(gp_Pnt(p[0], p[1], p[2])));
  return foot.NbPoints() ? std::min(d, foot.LowerDistance()) : d;
}

TEST(RingFaceMesh, RowsRunRadiallyFromTheHoleToTheOutline) {
  for (const bool two_halves : {false, true}) {
    const auto face = plate_with_hole(two_halves);
    const auto m = ring_face_mesh(face, 2.5);
    ASSERT_TRUE(m.has_value()) << two_halves;
    // The outline in its intervals (140 / 2.5), as many nodes round the hole, rows of
    // round(mean gap / size) quads.
    ASSERT_EQ(m->boundary.size(), 2 * 56u);
    EXPECT_EQ(m->quads.size() % 56, 0u);
    std::set<int> on_hole;
    for (const auto& seg : m->boundary) {
      EXPECT_LT(distance_to(seg.edge, m->nodes[seg.a]), 1e-6);  // every boundary node on its own edge
      EXPECT_LT(distance_to(seg.edge, m->nodes[seg.b]), 1e-6);
      const auto& a = m->nodes[seg.a];
      if (std::abs(std::hypot(a[0] - 20, a[1] - 15) - 5) < 1e-6) on_hole.insert(seg.a);
    }
    EXPECT_EQ(on_hole.size(), 56u);
    // Radially: each hole node lies on the ray from the centre to an outline node (but the two
    // taken by the half circles' vertices).
    int radial = 0;
    for (int h : on_hole) {
      const double hx = m->nodes[h][0] - 20, hy = m->nodes[h][1] - 15;
      for (const auto& seg : m->boundary) {
        const double ox = m->nodes[seg.a][0] - 20, oy = m->nodes[seg.a][1] - 15;
        if (std::hypot(ox, oy) > 5.5 && std::abs(hx * oy - hy * ox) < 1e-6 * std::hypot(ox, oy) && hx * ox + hy * oy > 0) {
          ++radial;
          break;
        }
      }
    }
    EXPECT_GE(radial, two_halves ? 54 : 56);
    const auto q = planar_quad_quality(m->nodes, m->quads, {0, 0, 1});
    EXPECT_GT(q.min, 0.5) << two_halves;  // before smoothing; the outline's corners are the worst
    EXPECT_GT(q.mean, 0.85) << two_halves;
  }
  // The two half circles meet at (25, 15) and (15, 15): each is a node of the ring.
  const auto halves = ring_face_mesh(plate_with_hole(true), 2.5);
  int at_vertices = 0;
  for (const auto& p : halves->nodes)
    at_vertices += (std::hypot(p[0] - 25, p[1] - 15) < 1e-9) + (std::hypot(p[0] - 15, p[1] - 15) < 1e-9);
  EXPECT_EQ(at_vertices, 2);
}

TEST(RingFaceMesh, RefusesFacesWithoutOneHole) {
  EXPECT_FALSE(ring_face_mesh(BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY()), 0, 40, 0, 30).Face(), 2.5)) << "no hole";
  BRepBuilderAPI_MakeFace two(gp_Pln(gp::XOY()), 0, 40, 0, 30);
  for (double x : {10.0, 30.0})
    two.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(x, 15, 0), gp::DZ()), 3))).Wire().Reversed()));
  EXPECT_FALSE(ring_face_mesh(two.Face(), 2.5)) << "two holes";
  // A hole near a corner of a long thin plate: rows from the far outline cross each other.
  BRepBuilderAPI_MakeFace thin(gp_Pln(gp::XOY()), 0, 200, 0, 10);
  thin.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(5, 5, 0), gp::DZ()), 2))).Wire().Reversed()));
  const auto folded = ring_face_mesh(thin.Face(), 2.5);
  if (folded) {  // if built, it must not fold: every quad convex and turned one way
    const auto q = planar_quad_quality(folded->nodes, folded->quads, {0, 0, 1});
    EXPECT_GT(q.min, 0);
  }
}

}  // namespace
}  // namespace hexpen::core
