#include "core/disk_mesh.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/quad_smoothing.hpp"

namespace hexpen::core {
namespace {

// A round face of radius 5 about (0, 0, 0), its outline one circle or two half circles (as
// STEP files often give a rod's end).
TopoDS_Face disk(bool two_halves) {
  const gp_Circ circle(gp::XOY(), 5);
  BRepBuilderAPI_MakeWire outline;
  if (two_halves) {
    outline.Add(BRepBuilderAPI_MakeEdge(circle, 0, M_PI).Edge());
    outline.Add(BRepBuilderAPI_MakeEdge(circle, M_PI, 2 * M_PI).Edge());
  } else {
    outline.Add(BRepBuilderAPI_MakeEdge(circle).Edge());
  }
  return BRepBuilderAPI_MakeFace(outline.Wire(), true).Face();
}

TEST(DiskFaceMesh, MeshesARoundFaceAsABlockWithRowsRoundIt) {
  for (const bool two_halves : {false, true})
    for (const double size : {0.5, 2.0}) {
      const auto m = disk_face_mesh(disk(two_halves), size);
      ASSERT_TRUE(m.has_value()) << two_halves << " " << size;
      // Every outline node on the circle, as many as the circle's intervals.
      std::set<int> on_outline;
      for (const auto& seg : m->boundary) {
        for (int k : {seg.a, seg.b}) {
          EXPECT_NEAR(std::hypot(m->nodes[k][0], m->nodes[k][1]), 5, 1e-6);
          on_outline.insert(k);
        }
      }
      EXPECT_EQ(on_outline.size(), m->boundary.size());
      // Four irregular nodes (three quads round each), all others regular inside.
      std::vector<int> valence(m->nodes.size(), 0);
      for (const auto& q : m->quads)
        for (int k : q) ++valence[k];
      int irregular = 0;
      for (int k = 0; k < int(m->nodes.size()); ++k)
        if (!on_outline.count(k) && valence[k] != 4) ++irregular;
      EXPECT_EQ(irregular, 4);
      // The area is the disk's (the polygon of the outline's nodes, within a chord's sagitta).
      double area = 0;
      for (const auto& q : m->quads) {
        const auto &p0 = m->nodes[q[0]], &p1 = m->nodes[q[1]], &p2 = m->nodes[q[2]],
                   &p3 = m->nodes[q[3]];
        area +=
            0.5 * std::abs((p2[0] - p0[0]) * (p3[1] - p1[1]) - (p2[1] - p0[1]) * (p3[0] - p1[0]));
      }
      EXPECT_NEAR(area, M_PI * 25, (size < 1 ? 0.01 : 0.03) * M_PI * 25);
      const auto q = planar_quad_quality(m->nodes, m->quads, {0, 0, 1});
      std::printf("disk r 5, size %.1f%s: %zu quads, scaled Jacobian min %.3f mean %.3f\n", size,
                  two_halves ? " (two halves)" : "", m->quads.size(), q.min, q.mean);
      // The shared rod (radius 5) swept from Gmsh's quads of its end at about size 2: mean 0.920.
      EXPECT_GT(q.min, 0.8);
      EXPECT_GT(q.mean, size < 1 ? 0.98 : 0.95);
    }
}

TEST(DiskFaceMesh, RefusesAFaceWithAHole) {
  BRepBuilderAPI_MakeFace plate(gp_Pln(gp::XOY()), 0, 40, 0, 30);
  BRepBuilderAPI_MakeWire hole;
  hole.Add(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(20, 15, 0), gp::DZ()), 5)).Edge());
  plate.Add(TopoDS::Wire(hole.Wire().Reversed()));
  EXPECT_FALSE(disk_face_mesh(plate.Face(), 2.5).has_value());
}

}  // namespace
}  // namespace hexpen::core
