#pragma once
// Private to core/: an all-quad mesh of one B-rep face, through Gmsh's C++ API (Debian's
// libgmsh-dev, built on the same OpenCASCADE): Frontal-Delaunay triangles recombined by the
// Blossom matching. Each boundary edge gets exactly `edge_intervals(edge)` segments, so faces
// that share an edge (and sweeps along it) agree on its nodes.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt.hxx>

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/interval_assignment.hpp"

namespace hexpen::core {

struct QuadMesh {
  std::vector<MeshPoint> nodes;
  std::vector<std::array<int, 4>> quads;
  struct Segment {
    int a = 0, b = 0;     // node indices
    TopoDS_Edge edge;     // the face's boundary edge it lies on
  };
  std::vector<Segment> boundary;
  bool subdivided = false;  // made at twice the size and split, see quad_mesh_face
};

// Whether each node of `m` lies on its boundary (an end of a boundary segment): the nodes a
// smoothing keeps fixed.
std::vector<bool> boundary_nodes(const QuadMesh& m);

// Intervals of a straight run of `length` for target element size `size`: even (so any face's
// boundary has an even count, which an all-quad mesh needs) and at least 2.
int edge_intervals(double length, double size);

// Intervals of an edge: as above for its length, and at least one per kMaxTurnPerInterval of the
// turning of its tangent, so a small hole is not a square. A function of the edge alone: every
// face and sweep that meets the edge splits it the same way.
int edge_intervals(const TopoDS_Edge& edge, double size);

// The edge's points every equal arc length (`intervals` + 1 of them), from `from` (one of its
// vertices) to the other end; empty if OpenCASCADE cannot space them.
std::vector<gp_Pnt> edge_points(const TopoDS_Edge& e, int intervals, const TopoDS_Vertex& from);

// The edge's nodes, from `from` (one of its vertices) to the other end: where the intervals place
// them (Intervals::nodes: carried there by a sweep), else every equal arc length (edge_points).
std::vector<gp_Pnt> edge_nodes(const TopoDS_Edge& e, const Intervals& intervals, const TopoDS_Vertex& from);

// The point of the edge halfway through its parameter range.
gp_Pnt edge_midpoint(const TopoDS_Edge& e);

// A wire's boundary nodes in the face's order round it, each edge split by its intervals: each
// node once (the first of each edge's), and the edge of the segment from each node to the next.
struct WireNodes {
  std::vector<gp_Pnt> points;
  std::vector<TopoDS_Edge> edges;
};
// Nothing if OpenCASCADE cannot space the points on an edge.
std::optional<WireNodes> wire_nodes(const TopoDS_Wire& wire, const TopoDS_Face& face, const Intervals& intervals);

// How quad_mesh_face may halve. Halved, Gmsh meshes at twice the size (quads, and triangles
// where the matching leaves some) and every element is split into quads through its edge
// midpoints: all new nodes are regular but the triangles' centres, so fewer nodes are irregular (a
// plate with a hole: 11 % against 18 %), which lifts the mean quality (a regular node's quads can
// all be square). A closed curve is never halved below three segments.
enum class Halving {
  never,             // Gmsh's quads at the size
  where_two_remain,  // halved unless a curve would be left with a single segment
  even_to_one,       // halved even so: where Blossom leaves triangles at the size (a small face
                     // whose short curves have two intervals each), the split is all quads
};

// The triangles Gmsh's Blossom matching pairs into quads: its Frontal-Delaunay (Mesh.Algorithm
// 6) or its Delaunay (5), whose different triangles pair differently. Where Blossom leaves
// triangles in a mesh at the size, the other, then MeshAdapt (1), is tried.
enum class Triangulation { frontal_delaunay, delaunay };

// `subdivided` says whether the mesh was halved.
// Throws ModelError (naming `face_name`) when Gmsh fails or, unhalved, leaves triangles.
QuadMesh quad_mesh_face(const TopoDS_Face& face, const Intervals& intervals, const std::string& face_name,
                        Halving halving = Halving::never, Triangulation triangulation = Triangulation::frontal_delaunay);

}  // namespace hexpen::core
