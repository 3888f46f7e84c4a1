#include "core/solid_volume.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <cmath>

#include "core/edge_tolerance_band.hpp"

namespace hexpen::core {
namespace {

struct MeshVolume {
  double volume = 0;
  double curved_area = 0;  // of the faces that are not planes: only they have chordal error
  double tolerance_volume = 0;
  gp_XYZ moment{0, 0, 0};  // first moment, for the centroid
  bool complete = true;
};

// Divergence theorem over a triangulation of a copy (the solid's own faces stay untouched).
MeshVolume triangulated_volume(const TopoDS_Shape& solid, double deflection) {
  TopoDS_Shape copy = BRepBuilderAPI_Copy(solid, /*copyGeom=*/false).Shape();
  BRepMesh_IncrementalMesh mesher(copy, deflection, /*isRelative=*/false, /*angle=*/0.2);
  MeshVolume m;
  for (TopExp_Explorer ex(copy, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull()) {
      m.complete = false;
      continue;
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const bool planar = BRepAdaptor_Surface(face, /*restriction=*/false).GetType() == GeomAbs_Plane;
    const double face_tolerance = BRep_Tool::Tolerance(face);
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      gp_XYZ A = tri->Node(a).Transformed(loc).XYZ(), B = tri->Node(b).Transformed(loc).XYZ(),
             C = tri->Node(c).Transformed(loc).XYZ();
      double v = A.Dot(B.Crossed(C)) / 6;
      m.volume += v;
      m.moment += (A + B + C) * (v / 4);  // the tetrahedron with the origin has centroid (A+B+C)/4
      const double area = (B - A).Crossed(C - A).Modulus() / 2;
      if (!planar) m.curved_area += area;
      m.tolerance_volume += face_tolerance * area;
    }
  }
  return m;
}

// Where two faces meet, each face's boundary lies anywhere within the edge's tolerance of the
// edge, so the closed boundary the volume integral runs over may gap or overlap by a strip that
// wide on either side. The integrand of the divergence theorem (x . n / 3) is at most a third of
// the solid's extent `reach`, so the integral may move by 2/3 x reach x tolerance x length for
// each edge with no material lost.
double edge_gap_volume(const TopoDS_Shape& solid, double reach) { return 2.0 / 3.0 * reach * edge_tolerance_band(solid); }

}  // namespace

SolidMeasure measure_solid(const TopoDS_Shape& solid, bool verify) {
  GProp_GProps props;
  if (verify)  // adaptive, to 1e-7 relative: 2-4x the time of the fixed Gauss rule
    BRepGProp::VolumeProperties(solid, props, /*Eps=*/1e-7, /*OnlyClosed=*/true);
  else
    BRepGProp::VolumeProperties(solid, props, /*OnlyClosed=*/true);
  SolidMeasure exact{props.Mass(), props.CentreOfMass()};
  if (!verify) return exact;
  exact.verified = true;

  Bnd_Box box;
  BRepBndLib::Add(solid, box);
  if (box.IsVoid()) return exact;
  const double diagonal = std::sqrt(box.SquareExtent());
  const double deflection = 5e-4 * diagonal;
  MeshVolume mesh = triangulated_volume(solid, deflection);
  if (!mesh.complete || mesh.volume <= 0) return exact;
  mesh.tolerance_volume += edge_gap_volume(solid, diagonal);
  exact.tolerance_volume = mesh.tolerance_volume;
  // Chords cut inside curved faces by at most `deflection` (on average 2/3 of it), so the
  // triangulation's volume is within deflection x curved area of the truth.
  if (std::abs(exact.volume - mesh.volume) <= deflection * mesh.curved_area) return exact;
  return {mesh.volume, gp_Pnt(mesh.moment / mesh.volume), true, true, mesh.tolerance_volume};
}

}  // namespace hexpen::core
