#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Circ.hxx>
#include <gtest/gtest.h>

#include <cmath>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

TopoDS_Face ring(double outer, double inner) {
  BRepBuilderAPI_MakeFace face(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), outer)).Edge()).Wire());
  face.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), inner)).Edge()).Wire().Reversed()));
  return face.Face();
}

TEST(PointInsideFace, FindsAPointInsideABoxsFace) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(2, 3, 4).Shape();
  for (TopExp_Explorer ex(box, TopAbs_FACE); ex.More(); ex.Next()) {
    gp_Pnt p;
    ASSERT_TRUE(point_inside_face(ex.Current(), p));
    EXPECT_EQ(BRepClass_FaceClassifier(TopoDS::Face(ex.Current()), p, 1e-7).State(), TopAbs_IN);
  }
}

TEST(PointInsideFace, FindsAPointInsideARingTooThinForItsGrid) {
  // A ring of radii 15 and 16 (a bore's fillet seen along the bore): no point of a 7 x 7 grid
  // over its box lies in it, so the point is stepped in from an edge.
  gp_Pnt p;
  ASSERT_TRUE(point_inside_face(ring(16, 15), p));
  const double r = std::hypot(p.X(), p.Y());
  EXPECT_GT(r, 15);
  EXPECT_LT(r, 16);
  EXPECT_NEAR(p.Z(), 0, 1e-12);
}

}  // namespace
}  // namespace hexpen::core
