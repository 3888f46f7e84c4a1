#include "core/distance_to_surface.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <Geom_Line.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include <cmath>

namespace hexpen::core {
namespace {

// The first face of `shape` whose surface is of `type`.
TopoDS_Face face_of(const TopoDS_Shape& shape, GeomAbs_SurfaceType type) {
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next())
    if (BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() == type) return TopoDS::Face(ex.Current());
  return {};
}

TEST(FarthestFromSurface, IsTheLargestDistanceToAPlaneEvenPastTheFacesOutline) {
  const TopoDS_Face square = BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY()), 0, 1, 0, 1).Face();
  EXPECT_NEAR(farthest_from_surface(square, {gp_Pnt(0.5, 0.5, 0), gp_Pnt(5, 5, 0)}), 0, 1e-12);
  EXPECT_NEAR(farthest_from_surface(square, {gp_Pnt(0.5, 0.5, 0.1), gp_Pnt(0.2, 0.2, -0.3)}), 0.3, 1e-12);
}

TEST(FarthestFromSurface, MeasuresCylindersConesSpheresAndToriExactly) {
  const TopoDS_Face cylinder = face_of(BRepPrimAPI_MakeCylinder(2, 5).Shape(), GeomAbs_Cylinder);
  EXPECT_NEAR(farthest_from_surface(cylinder, {gp_Pnt(2, 0, 1), gp_Pnt(0, 2.5, 9)}), 0.5, 1e-12);
  // A cone from radius 2 at z = 0 to 1 at z = 1 (45 degrees): (3, 0, 0) is sqrt(1/2) off it.
  const TopoDS_Face cone = face_of(BRepPrimAPI_MakeCone(2, 1, 1).Shape(), GeomAbs_Cone);
  EXPECT_NEAR(farthest_from_surface(cone, {gp_Pnt(1.5, 0, 0.5)}), 0, 1e-12);
  EXPECT_NEAR(farthest_from_surface(cone, {gp_Pnt(3, 0, 0)}), std::sqrt(0.5), 1e-12);
  const TopoDS_Face sphere = face_of(BRepPrimAPI_MakeSphere(3).Shape(), GeomAbs_Sphere);
  EXPECT_NEAR(farthest_from_surface(sphere, {gp_Pnt(0, 0, 3), gp_Pnt(1, 0, 0)}), 2, 1e-12);
  // A torus of radii 5 and 1: the sharp corner a fillet of radius 1 rounds is sqrt 2 - 1 off it.
  const TopoDS_Face torus = face_of(BRepPrimAPI_MakeTorus(5, 1).Shape(), GeomAbs_Torus);
  EXPECT_NEAR(farthest_from_surface(torus, {gp_Pnt(6, 0, 0), gp_Pnt(4, 0, 1)}), std::sqrt(2.0) - 1, 1e-12);
}

TEST(FarthestFromSurface, ProjectsOntoOtherSurfaces) {
  // The cylinder's side converted to a B-spline surface: measured by projection, the same.
  const TopoDS_Face side = TopoDS::Face(BRepBuilderAPI_NurbsConvert(face_of(BRepPrimAPI_MakeCylinder(2, 5).Shape(), GeomAbs_Cylinder)).Shape());
  ASSERT_EQ(BRepAdaptor_Surface(side).GetType(), GeomAbs_BSplineSurface);
  EXPECT_NEAR(farthest_from_surface(side, {gp_Pnt(2, 0, 1), gp_Pnt(0, 2.5, 3)}), 0.5, 1e-6);
}

TEST(FarthestFromSurface, ProjectsPastAPeriodicFacesSeam) {
  // Half a cylinder of radius 2 turned from a line (a surface of revolution, measured by
  // projection): a point on the cylinder just past the face's end is on its surface, 0 off it.
  // (Projected only within the face's parameters, clamped to the turn's 0 to 2 pi, it was found
  // 4 off: the far end of the half.)
  const Handle(Geom_Surface) turned = new Geom_SurfaceOfRevolution(new Geom_Line(gp_Pnt(2, 0, 0), gp::DZ()), gp::OZ());
  const TopoDS_Face half = BRepBuilderAPI_MakeFace(turned, 0, M_PI, 0, 5, 1e-7).Face();
  ASSERT_EQ(BRepAdaptor_Surface(half).GetType(), GeomAbs_SurfaceOfRevolution);
  EXPECT_NEAR(farthest_from_surface(half, {gp_Pnt(2, 0, 1), gp_Pnt(2 * std::cos(-0.2), 2 * std::sin(-0.2), 2)}), 0, 1e-6);
  EXPECT_NEAR(farthest_from_surface(half, {gp_Pnt(0, 2.5, 1)}), 0.5, 1e-6);
}

}  // namespace
}  // namespace hexpen::core
