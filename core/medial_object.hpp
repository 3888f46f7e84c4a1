#pragma once
// The 3D medial object of a volume, computed from a Voronoi diagram of labelled boundary
// samples (../shared/design/medial.md): its sheets with their two defining B-rep entities, the
// flaps (sheets that reach the boundary) and the trimmed rest, the junction curves with their
// valence, and the medial vertices.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace hexpen::core {

struct MedialOptions {
  double spacing = 0;        // sampling distance h; 0: an eighth of the volume's thinnest box side
  std::size_t max_samples = 200000;  // h grows until the boundary needs no more samples than this
  unsigned threads = 0;              // 0: every core (at most two); the result is the same for any
  unsigned seed = 7;                 // of the random sampling: the topology must not depend on it
};

struct MedialSheetInfo {
  std::string entity_a, entity_b;  // "surface 3", "curve 12" (a concave curve)
  double area = 0, min_radius = 0, max_radius = 0;
  std::array<double, 3> centre{};
  bool flap = false;
  int sides = 0;  // the junction curves that bound it: four-sided sheets have linking surfaces
  std::vector<std::array<float, 3>> triangles;  // the sheet's surface, three corners a triangle: for drawing
};

using Point3d = std::array<double, 3>;

struct MedialCurveInfo {
  std::vector<std::string> entities;
  int valence = 0;
  std::vector<int> sheets;  // indices into MedialSummary::sheets
  double length = 0;
  std::vector<Point3d> polyline;               // its balls' centres, in order along it
  std::vector<std::vector<Point3d>> touching;  // per entity: where its balls touch it, in order
  int trimmed_valence(const std::vector<MedialSheetInfo>& all) const;  // its sheets that are no flaps
};

// A sweepable region found on the medial object: trimmed sheets joined across valence-2 curves
// (Algorithm 1 of seed 000, largest sheet first). Swept between the two sides of its defining
// entities: from the source faces to the target faces.
// Non-manifold groups (Algorithm 2) join the two-manifold groups of four-sided sheets around
// a junction of trimmed valence three or more; they sweep along that junction (an N-junction).
struct MedialGroup {
  int id = 0;
  std::string kind = "two_manifold";  // or "non_manifold"
  std::vector<int> sheets;
  std::vector<std::string> source_faces, target_faces;
  std::vector<std::string> linking_faces;   // the other surfaces around it: the sweep's sides
  std::array<double, 3> sweep_direction{};  // unit; from the sources towards the targets
  std::vector<int> n_junctions;             // indices into MedialSummary::curves
  bool round_a_feature = false;  // joined where flaps meet (sheets round a hole), swept along it
};

// A junction curve by the part it plays (seed 000, section 5.1): an M-junction splits different
// sweepable groups, and where it touches the boundary lies an ideal cutting position; an
// N-junction lies inside a non-manifold group and gives its sweep direction.
struct MedialJunction {
  int curve = 0;      // index into MedialSummary::curves
  char kind = 'M';    // 'M' or 'N'
  std::vector<int> groups;  // the ids of the groups around it
};

// Where the medial object is not a generic one of sheets, curves and four-entity vertices: a
// vertex touching five or more entities (a cube's centre), or no trimmed sheet at all (a rod,
// whose trimmed medial object is its axis).
struct MedialDegeneracy {
  std::string kind;  // "vertex" or "no_trimmed_sheet"
  std::vector<std::string> entities;
  Point3d point{};
};

struct MedialSummary {
  int volume_id = 0;
  double spacing = 0;
  std::size_t samples = 0;
  std::vector<MedialSheetInfo> sheets;
  std::vector<MedialCurveInfo> curves;
  int vertices = 0;
  std::vector<MedialGroup> groups;
  std::vector<MedialJunction> junctions;
  std::vector<MedialDegeneracy> degenerate;
  std::vector<std::string> warnings;  // e.g. features finer than the sampling allows
  int flaps() const;
  int trimmed_sheets() const;
  std::map<int, int> curves_by_valence() const;
  double seconds_sampling = 0, seconds_medial = 0, seconds_grouping = 0;
};

// Throws ModelError for an unknown volume.
MedialSummary medial_object(const Model& model, int volume_id, const MedialOptions& options = {});

}  // namespace hexpen::core
