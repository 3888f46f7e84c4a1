#include "core/quad_mesher.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>
#include <gp_Circ.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <memory>
#include <set>

#include "core/model.hpp"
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

TEST(QuadMeshFace, EveryNodeIsACornerOfAQuad) {
  // Gmsh lists a curve's nodes for the curve and again for the face: each is taken once.
  for (Halving halving : {Halving::never, Halving::where_two_remain}) {
    const auto m = quad_mesh_face(plate_with_hole(), 2, "plate", halving);
    std::vector<bool> used(m.nodes.size(), false);
    for (const auto& q : m.quads)
      for (int n : q) used[n] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  }
}

TEST(QuadMeshFace, TheSameFaceMeshesTheSameEveryTime) {
  // Gmsh's own numbering follows its objects' addresses, which change from call to call (and
  // from run to run); the mesh does not. Each call here meshes a fresh copy of the face, with
  // other allocations alive in between so that nothing lands where it did.
  std::vector<std::unique_ptr<std::vector<double>>> clutter;
  std::vector<QuadMesh> meshes;
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 50; ++j) clutter.push_back(std::make_unique<std::vector<double>>(std::size_t(17 * (k + 1) + j)));
    meshes.push_back(quad_mesh_face(plate_with_hole(), 2, "plate", Halving::where_two_remain));
  }
  for (std::size_t k = 1; k < meshes.size(); ++k) {
    EXPECT_EQ(meshes[k].nodes, meshes[0].nodes);
    EXPECT_EQ(meshes[k].quads, meshes[0].quads);
    ASSERT_EQ(meshes[k].boundary.size(), meshes[0].boundary.size());
    for (std::size_t i = 0; i < meshes[0].boundary.size(); ++i) {
      EXPECT_EQ(meshes[k].boundary[i].a, meshes[0].boundary[i].a);
      EXPECT_EQ(meshes[k].boundary[i].b, meshes[0].boundary[i].b);
    }
  }
}

TEST(QuadMeshFace, SubdividedMeshKeepsTheIntervalsAndHasFewerIrregularNodes) {
  const auto face = plate_with_hole();
  const auto plain = quad_mesh_face(face, 2, "plate");
  const auto split = quad_mesh_face(face, 2, "plate", Halving::where_two_remain);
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

TEST(QuadMeshFace, DelaunaysTrianglesPairIntoAnotherMesh) {
  // A second candidate for the sweeper to compare: as valid, laid out otherwise.
  const auto face = plate_with_hole();
  const auto frontal = quad_mesh_face(face, 2, "plate", Halving::where_two_remain);
  const auto delaunay = quad_mesh_face(face, 2, "plate", Halving::where_two_remain, Triangulation::delaunay);
  ASSERT_TRUE(delaunay.subdivided);
  expect_valid(delaunay, face, 2);
  EXPECT_NE(delaunay.nodes.size(), frontal.nodes.size());
}

TEST(QuadMeshFace, ACurveTooShortToHalveLeavesTheFaceUnsplit) {
  // A 40 x 6 strip at size 4: its short sides get 2 intervals, halved a single segment.
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY()), 0, 40, 0, 6).Face();
  const auto m = quad_mesh_face(face, 4, "strip", Halving::where_two_remain);
  EXPECT_FALSE(m.subdivided);
  expect_valid(m, face, 4);
}

// The outline of HexMe i03o_m3's plate beside one leg (z = 0, x 45..75): a 7 mm side, lines and
// concave quarter circles of radius 12 and 6.
TopoDS_Face i03_plate_wing() {
  auto line = [](gp_Pnt a, gp_Pnt b) { return BRepBuilderAPI_MakeEdge(a, b).Edge(); };
  auto arc = [](gp_Pnt a, gp_Pnt m, gp_Pnt b) { return BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(a, m, b).Value()).Edge(); };
  const double s = std::sqrt(0.5);
  BRepBuilderAPI_MakeWire wire;
  wire.Add(line({45, 44, 0}, {45, 37, 0}));
  wire.Add(line({45, 37, 0}, {45, 0, 0}));
  wire.Add(arc({45, 0, 0}, {57 - 12 * s, 12 * s, 0}, {57, 12, 0}));
  wire.Add(arc({57, 12, 0}, {57 + 12 * s, 24 - 12 * s, 0}, {69, 24, 0}));
  wire.Add(line({69, 24, 0}, {69, 44, 0}));
  wire.Add(arc({69, 44, 0}, {75 - 6 * s, 44 + 6 * s, 0}, {75, 50, 0}));
  wire.Add(line({75, 50, 0}, {51, 50, 0}));
  wire.Add(arc({51, 50, 0}, {51 - 6 * s, 44 + 6 * s, 0}, {45, 44, 0}));
  return BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
}

TEST(QuadMeshFace, WhereBlossomLeavesTrianglesAFaceWithShortCurvesIsHalvedEvenSo) {
  const auto face = i03_plate_wing();
  // At size 3 the 7 mm side gets two intervals, so the face is not halved, and Blossom's
  // matching of Gmsh's triangles at the size leaves some (with every algorithm and a finer inside).
  EXPECT_THROW(quad_mesh_face(face, 3, "wing", Halving::where_two_remain), ModelError);
  auto m = quad_mesh_face(face, 3, "wing", Halving::even_to_one);
  EXPECT_TRUE(m.subdivided);
  // A single coarse segment's midpoint put on its curve can fold a quad; the smoothing every
  // planar source face gets (core/quad_smoothing.hpp) unfolds it.
  orient_planar_quads(m.nodes, m.quads, {0, 0, 1});
  std::vector<bool> fixed(m.nodes.size(), false);
  for (const auto& seg : m.boundary) fixed[seg.a] = fixed[seg.b] = true;
  smooth_planar_quads(m.nodes, m.quads, fixed, {0, 0, 1});
  expect_valid(m, face, 3);
  const auto q = planar_quad_quality(m.nodes, m.quads, {0, 0, 1});
  std::printf("i03 wing halved at size 3: %zu quads, min %.3f, mean %.3f\n", m.quads.size(), q.min, q.mean);
}

// A link: two bosses of radius 30 whose centres lie 180 apart, joined by straight sides tangent
// to them, each boss with a hole of radius 10. Its outline runs on smoothly everywhere.
TopoDS_Face link_face() {
  const gp_Circ left(gp_Ax2(gp_Pnt(0, 0, 0), gp::DZ()), 30), right(gp_Ax2(gp_Pnt(180, 0, 0), gp::DZ()), 30);
  BRepBuilderAPI_MakeWire outline;
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, -30, 0), gp_Pnt(180, -30, 0)).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(right, gp_Pnt(180, -30, 0), gp_Pnt(180, 30, 0), true).Value()).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(180, 30, 0), gp_Pnt(0, 30, 0)).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(left, gp_Pnt(0, 30, 0), gp_Pnt(0, -30, 0), true).Value()).Edge());
  BRepBuilderAPI_MakeFace link(outline.Wire(), true);
  for (double x : {0.0, 180.0}) {
    const TopoDS_Wire hole = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(x, 0, 0), gp::DZ()), 10)));
    link.Add(TopoDS::Wire(hole.Reversed()));
  }
  return link.Face();
}

TEST(QuadMeshFace, AHalvedMeshHasNoFlatCornerWhereTheBoundaryRunsOnSmoothly) {
  // Blossom leaves quads with two boundary sides at a node of the link's smooth outline; split as
  // they were, each gave a quad whose corner there was nearly straight (at size 4: 0.131, at 6:
  // 0.195). Cut into triangles from that node first, no corner on two boundary sides is flat.
  const auto face = link_face();
  for (double size : {4.0, 6.0}) {
    const auto m = quad_mesh_face(face, size, "link", Halving::where_two_remain);
    ASSERT_TRUE(m.subdivided);
    expect_valid(m, face, size);
    std::set<std::pair<int, int>> outside;
    for (const auto& seg : m.boundary) outside.insert(std::minmax(seg.a, seg.b));
    auto quads = m.quads;
    orient_planar_quads(m.nodes, quads, {0, 0, 1});
    int flat = 0;
    for (const auto& q : quads)
      for (int c = 0; c < 4; ++c)
        if (outside.count(std::minmax(q[(c + 3) % 4], q[c])) && outside.count(std::minmax(q[c], q[(c + 1) % 4]))) {
          const std::array<MeshPoint, 4> corner{m.nodes[q[c]], m.nodes[q[(c + 1) % 4]], m.nodes[q[(c + 2) % 4]], m.nodes[q[(c + 3) % 4]]};
          flat += quad_scaled_jacobian(corner, {0, 0, 1}) < 0.5;
        }
    EXPECT_EQ(flat, 0) << "size " << size;
  }
}

}  // namespace
}  // namespace hexpen::core
