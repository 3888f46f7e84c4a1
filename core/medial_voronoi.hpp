#pragma once
// Private to core/: the medial object from labelled boundary samples (../shared/design/medial.md).
// The Delaunay triangulation of the samples (CGAL) is dual to their Voronoi diagram; the
// Voronoi facets between samples of different B-rep entities, inside the solid where the balls
// are inscribed, are the medial sheets, labelled by their two defining entities. Plain data in
// and out: no OpenCASCADE here, and CGAL stays in the .cpp.
#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace hexpen::core {

struct BoundarySample {
  std::array<double, 3> point{}, normal{};  // outward unit normal (unused for edge samples)
  int label = 0;                            // the B-rep entity the sample lies on
  bool on_edge = false;                     // a sample of a concave edge
};

struct MedialSheet {
  int label_a = 0, label_b = 0;  // its defining entities
  int facets = 0;
  double area = 0;
  double min_radius = 0, max_radius = 0;  // of the balls on it
  std::array<double, 3> centre{};         // area-weighted centroid
  bool flap = false;                      // reaches the boundary (its balls shrink to nothing)
  std::vector<std::array<float, 3>> triangles;  // its facets as triangle fans, three corners each: for drawing
};

struct MedialCurve {
  std::vector<int> labels;  // the defining entities around it (three or more)
  int valence = 0;          // the number of sheets around it
  std::vector<int> sheets;  // indices into MedialResult::sheets
  int segments = 0;
  double length = 0;
  std::vector<std::array<double, 3>> polyline;  // its balls' centres, in order along it
  // Per label, the touching sites: where its balls touch that entity (the boundary samples of
  // its Delaunay triangles), in the same order.
  std::vector<std::vector<std::array<double, 3>>> touching;
};

struct MedialVertexCluster {
  std::vector<int> labels;  // four or more defining entities
  std::array<double, 3> point{};
  double radius = 0;        // the largest ball of the cluster
};

struct MedialResult {
  std::vector<MedialSheet> sheets;
  std::vector<MedialCurve> curves;
  std::vector<MedialVertexCluster> vertices;
  std::size_t samples = 0, cells = 0, kept_cells = 0;
};

// `faces_of_edge`: for each (concave) edge label, the face labels it bounds (a sheet between a
// face and its own edge is not medial). `meeting_at_boundary`: the label pairs whose sheet reaches
// the boundary where they meet, a flap: faces at a convex edge, a concave curve and a face it ends on. `spacing`: the sampling
// distance h. `threads`: how many to use, 0 for every core (at most two); the result is the
// same for any number.
MedialResult medial_from_samples(const std::vector<BoundarySample>& samples,
                                 const std::map<int, std::vector<int>>& faces_of_edge,
                                 const std::set<std::pair<int, int>>& meeting_at_boundary, double spacing,
                                 unsigned threads = 0);

}  // namespace hexpen::core
