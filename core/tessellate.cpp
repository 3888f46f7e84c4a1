#include "core/tessellate.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Face.hxx>

#include "core/model_impl.hpp"

namespace hexpen::core {

TriangleMesh tessellate(const Model& model, double deflection) {
  TriangleMesh mesh;
  if (model.empty()) return mesh;
  const TopoDS_Compound shape = model.impl().compound();
  BRepMesh_IncrementalMesh mesher(shape, deflection, /*isRelative=*/false, /*angle=*/0.3);
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  for (int f = 1; f <= faces.Extent(); ++f) {
    const TopoDS_Face& face = TopoDS::Face(faces(f));
    TopLoc_Location loc;
    Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull()) continue;
    if (!tri->HasNormals()) tri->ComputeNormals();
    const gp_Trsf& trsf = loc.Transformation();
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      gp_Pnt p = tri->Node(i).Transformed(trsf);
      gp_Dir n = tri->Normal(i).Transformed(trsf);
      if (reversed) n.Reverse();
      mesh.positions.push_back({float(p.X()), float(p.Y()), float(p.Z())});
      mesh.normals.push_back({float(n.X()), float(n.Y()), float(n.Z())});
    }
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      mesh.triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
      mesh.triangle_surface.push_back(model.impl().ids.id(EntityKind::Surface, face));
    }
  }
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  for (int e = 1; e <= edges.Extent(); ++e) {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(e));
    if (BRep_Tool::Degenerated(edge)) continue;
    try {
      BRepAdaptor_Curve curve(edge);
      GCPnts_TangentialDeflection points(curve, /*angular=*/0.3, deflection);
      TriangleMesh::CurveLine line{model.impl().ids.id(EntityKind::Curve, edge), {}};
      for (int i = 1; i <= points.NbPoints(); ++i) {
        const gp_Pnt p = points.Value(i);
        line.points.push_back({float(p.X()), float(p.Y()), float(p.Z())});
      }
      if (line.points.size() >= 2) mesh.curves.push_back(std::move(line));
    } catch (const Standard_Failure&) {
      // An edge without a usable 3D curve is left undrawn; its faces still are.
    }
  }
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  for (int v = 1; v <= vertices.Extent(); ++v) {
    const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(v)));
    mesh.vertices.push_back({model.impl().ids.id(EntityKind::Vertex, vertices(v)), {float(p.X()), float(p.Y()), float(p.Z())}});
  }
  return mesh;
}

}  // namespace hexpen::core
