#include "core/quad_mesher.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gmsh.h>

#include <cmath>
#include <limits>
#include <map>

#include "core/gmsh_runtime.hpp"
#include "core/model.hpp"

namespace hexpen::core {
namespace {

gp_Pnt edge_midpoint(const TopoDS_Edge& e) {
  BRepAdaptor_Curve c(e);
  return c.Value((c.FirstParameter() + c.LastParameter()) / 2);
}

}  // namespace

int edge_intervals(double length, double size) {
  if (!(size > 0) || !std::isfinite(length)) return 2;
  return 2 * std::max(1, int(std::lround(length / (2 * size))));
}

QuadMesh quad_mesh_face(const TopoDS_Face& face, double size, const std::string& face_name) {
  const auto lock = lock_gmsh();
  gmsh::clear();
  gmsh::model::add("face");
  QuadMesh result;
  try {
    gmsh::vectorpair imported;
    TopoDS_Shape shape = face;
    gmsh::model::occ::importShapesNativePointer(&shape, imported, false);
    gmsh::model::occ::synchronize();
    gmsh::vectorpair curves;
    gmsh::model::getEntities(curves, 1);
    // Gmsh's curves back to the face's edges, by midpoint.
    std::vector<TopoDS_Edge> edges;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
      if (!BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) edges.push_back(TopoDS::Edge(ex.Current()));
    std::map<int, TopoDS_Edge> edge_of_curve;
    for (const auto& [dim, tag] : curves) {
      std::vector<double> lo, hi, xyz;
      gmsh::model::getParametrizationBounds(1, tag, lo, hi);
      gmsh::model::getValue(1, tag, {(lo[0] + hi[0]) / 2}, xyz);
      const gp_Pnt mid(xyz[0], xyz[1], xyz[2]);
      double best = std::numeric_limits<double>::max();
      for (const auto& e : edges)
        if (double d = edge_midpoint(e).Distance(mid); d < best) best = d, edge_of_curve[tag] = e;
      BRepAdaptor_Curve c(edge_of_curve[tag]);
      const double length = GCPnts_AbscissaPoint::Length(c);
      gmsh::model::mesh::setTransfiniteCurve(tag, edge_intervals(length, size) + 1);
    }
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::option::setNumber("Mesh.MeshSizeMin", size / 4);
    gmsh::option::setNumber("Mesh.Algorithm", 6);              // Frontal-Delaunay
    gmsh::option::setNumber("Mesh.RecombineAll", 1);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);  // Blossom
    // Laplacian passes over the quads: 5 lift the demo's worst hex from 0.59 to 0.69 and its
    // mean from 0.914 to 0.919; more change nothing.
    gmsh::option::setNumber("Mesh.Smoothing", 5);
    gmsh::model::mesh::generate(2);

    std::vector<std::size_t> tags;
    std::vector<double> coords, params;
    gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, true, false);
    std::map<std::size_t, int> index;
    for (std::size_t i = 0; i < tags.size(); ++i) {
      index[tags[i]] = int(result.nodes.size());
      result.nodes.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
    }
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh::model::mesh::getElements(types, elements, nodes, 2);
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != 3) throw ModelError(face_name + ": Gmsh left " + std::to_string(elements[t].size()) + " non-quad elements");
      for (std::size_t i = 0; i + 3 < nodes[t].size(); i += 4)
        result.quads.push_back({index.at(nodes[t][i]), index.at(nodes[t][i + 1]), index.at(nodes[t][i + 2]), index.at(nodes[t][i + 3])});
    }
    for (const auto& [dim, tag] : curves) {
      std::vector<int> ctypes;
      std::vector<std::vector<std::size_t>> celements, cnodes;
      gmsh::model::mesh::getElements(ctypes, celements, cnodes, 1, tag);
      for (std::size_t t = 0; t < ctypes.size(); ++t)
        for (std::size_t i = 0; i + 1 < cnodes[t].size(); i += 2)
          result.boundary.push_back({index.at(cnodes[t][i]), index.at(cnodes[t][i + 1]), edge_of_curve[tag]});
    }
  } catch (const ModelError&) {
    gmsh::clear();
    throw;
  } catch (const std::exception& e) {
    gmsh::clear();
    throw ModelError(face_name + ": Gmsh could not mesh it: " + e.what());
  }
  gmsh::clear();
  if (result.quads.empty()) throw ModelError(face_name + ": Gmsh made no quads");
  return result;
}

}  // namespace hexpen::core
