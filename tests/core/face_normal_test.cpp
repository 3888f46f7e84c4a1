#include "core/face_normal.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRep_Tool.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Geom_Plane.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax3.hxx>
#include <gtest/gtest.h>

namespace hexpen::core {
namespace {

// A unit square in z = 0 on a plane whose frame is right- or left-handed (its y axis reversed).
TopoDS_Face square(bool left_handed) {
  gp_Ax3 frame(gp::Origin(), gp::DZ(), gp::DX());
  if (left_handed) frame.YReverse();
  return BRepBuilderAPI_MakeFace(new Geom_Plane(frame), 0, 1, 0, 1, 1e-7).Face();
}

TEST(PlanarOutwardNormal, IsTheSurfaceNormalWhateverTheFrameAndFlipsWithTheFace) {
  const auto right = planar_outward_normal(square(false));
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR(right->Z(), 1, 1e-12);
  // Left-handed: the axis is still +z, but u x v (the surface normal) is -z.
  const auto left = planar_outward_normal(square(true));
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(left->Z(), -1, 1e-12);
  const auto reversed = planar_outward_normal(TopoDS::Face(square(true).Reversed()));
  ASSERT_TRUE(reversed.has_value());
  EXPECT_NEAR(reversed->Z(), 1, 1e-12);
}

TEST(PlanarOutwardNormal, PointsOutOfASolidAndIsNothingOnACurvedFace) {
  int planes = 0, curved = 0;
  for (TopExp_Explorer ex(BRepPrimAPI_MakeCylinder(2, 5).Shape(), TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face face = TopoDS::Face(ex.Current());
    const auto n = planar_outward_normal(face);
    if (!n) {
      ++curved;
      continue;
    }
    ++planes;
    TopExp_Explorer v(face, TopAbs_VERTEX);
    const double z = BRep_Tool::Pnt(TopoDS::Vertex(v.Current())).Z();
    EXPECT_NEAR(n->Z(), z > 2.5 ? 1 : -1, 1e-12) << "the end at z = " << z;
  }
  EXPECT_EQ(planes, 2);
  EXPECT_EQ(curved, 1);
}

}  // namespace
}  // namespace hexpen::core
