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
};

struct MedialSheetInfo {
  std::string entity_a, entity_b;  // "surface 3", "curve 12" (a concave curve)
  double area = 0, min_radius = 0, max_radius = 0;
  std::array<double, 3> centre{};
  bool flap = false;
  std::vector<std::array<float, 3>> triangles;  // the sheet's surface, three corners a triangle: for drawing
};

struct MedialCurveInfo {
  std::vector<std::string> entities;
  int valence = 0;
  std::vector<int> sheets;  // indices into MedialSummary::sheets
  double length = 0;
};

// A sweepable region found on the medial object: trimmed sheets joined across valence-2 curves
// (Algorithm 1 of seed 000, largest sheet first). Swept between the two sides of its defining
// entities: from the source faces to the target faces.
struct MedialGroup {
  int id = 0;
  std::string kind = "two_manifold";
  std::vector<int> sheets;
  std::vector<std::string> source_faces, target_faces;
  std::array<double, 3> sweep_direction{};  // unit; from the sources towards the targets
};

struct MedialSummary {
  int volume_id = 0;
  double spacing = 0;
  std::size_t samples = 0;
  std::vector<MedialSheetInfo> sheets;
  std::vector<MedialCurveInfo> curves;
  int vertices = 0;
  std::vector<MedialGroup> groups;
  int flaps() const;
  int trimmed_sheets() const;
  std::map<int, int> curves_by_valence() const;
  double seconds_sampling = 0, seconds_medial = 0, seconds_grouping = 0;
};

// Throws ModelError for an unknown volume.
MedialSummary medial_object(const Model& model, int volume_id, const MedialOptions& options = {});

}  // namespace hexpen::core
