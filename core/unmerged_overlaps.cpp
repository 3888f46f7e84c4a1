#include <BRepBndLib.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>

#include <cmath>
#include <set>

#include "core/model_impl.hpp"

namespace hexpen::core {

bool point_inside_face(const TopoDS_Shape& shape, gp_Pnt& point) {
  const TopoDS_Face& face = TopoDS::Face(shape);
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  const double tol = BRep_Tool::Tolerance(face);
  // Try the centre first, then a widening grid: faces with holes have no centre.
  constexpr int n = 7;
  for (int ring = 0; ring <= n / 2; ++ring)
    for (int i = n / 2 - ring; i <= n / 2 + ring; ++i)
      for (int j = n / 2 - ring; j <= n / 2 + ring; ++j) {
        gp_Pnt2d uv(u0 + (u1 - u0) * (i + 0.5) / n, v0 + (v1 - v0) * (j + 0.5) / n);
        BRepClass_FaceClassifier classifier(face, uv, tol);
        if (classifier.State() == TopAbs_IN) {
          point = surface->Value(uv.X(), uv.Y());
          return true;
        }
      }
  // A thin face the grid misses (a fillet's shadow, a ring a millimetre wide): step off the
  // middle of each edge, square to it in the face's parameters, less far each time.
  const double span = std::hypot(u1 - u0, v1 - v0);
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    double first = 0, last = 0;
    const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(TopoDS::Edge(ex.Current()), face, first, last);
    if (pcurve.IsNull()) continue;
    gp_Pnt2d mid;
    gp_Vec2d along;
    pcurve->D1((first + last) / 2, mid, along);
    if (along.Magnitude() < 1e-12) continue;
    const gp_Vec2d across = gp_Vec2d(-along.Y(), along.X()).Normalized();
    for (double step = 1e-2 * span; step > 1e-6 * span; step /= 4)
      for (double side : {1.0, -1.0}) {
        const gp_Pnt2d uv = mid.Translated(across * (side * step));
        if (BRepClass_FaceClassifier(face, uv, tol).State() == TopAbs_IN) {
          point = surface->Value(uv.X(), uv.Y());
          return true;
        }
      }
  }
  return false;
}

int count_unmerged_overlaps(const Model& model) {
  const auto& volumes = model.impl().volumes;
  struct FreeFace {
    int volume;
    TopoDS_Shape face;
    Bnd_Box box;
  };
  TopTools_IndexedDataMapOfShapeListOfShape face_solids;
  TopExp::MapShapesAndUniqueAncestors(model.impl().compound(), TopAbs_FACE, TopAbs_SOLID, face_solids);
  std::vector<FreeFace> free_faces;
  for (const auto& v : volumes) {
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(v.solid, TopAbs_FACE, faces);
    for (int i = 1; i <= faces.Extent(); ++i) {
      if (face_solids.FindFromKey(faces(i)).Extent() != 1) continue;
      FreeFace f{v.id, faces(i), {}};
      BRepBndLib::Add(faces(i), f.box);
      f.box.Enlarge(1e-6);
      free_faces.push_back(f);
    }
  }
  // A point inside face a that lies on face b: they overlap (tested both ways, counted once).
  std::set<std::pair<std::size_t, std::size_t>> overlapping;
  for (std::size_t a = 0; a < free_faces.size(); ++a) {
    gp_Pnt inside;
    bool have_point = false, probed = false;
    for (std::size_t b = 0; b < free_faces.size(); ++b) {
      if (free_faces[a].volume == free_faces[b].volume) continue;
      if (free_faces[a].box.IsOut(free_faces[b].box)) continue;
      if (!probed) have_point = point_inside_face(free_faces[a].face, inside), probed = true;
      if (!have_point) break;
      BRepExtrema_DistShapeShape dist(BRepBuilderAPI_MakeVertex(inside).Vertex(), free_faces[b].face);
      double tol = std::max(1e-6, BRep_Tool::Tolerance(TopoDS::Face(free_faces[b].face)) * 2);
      if (dist.IsDone() && dist.Value() < tol) overlapping.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return static_cast<int>(overlapping.size());
}

}  // namespace hexpen::core
