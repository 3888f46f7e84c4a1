#include "core/medial_database.hpp"

#include <algorithm>
#include <limits>

namespace hexpen::core {
namespace {

// Grows the entity's box over `points` and puts its centre at their mean.
template <class Points>
void bound(MedialEntity& e, const Points& points) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  e.bbox = {inf, inf, inf, -inf, -inf, -inf};
  Point3d sum{};
  std::size_t n = 0;
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      e.bbox[k] = std::min(e.bbox[k], double(p[k])), e.bbox[k + 3] = std::max(e.bbox[k + 3], double(p[k]));
      sum[k] += p[k];
    }
    ++n;
  }
  if (n == 0) e.bbox = {};
  for (int k = 0; k < 3; ++k) e.centre[k] = n ? sum[k] / n : 0;
}

void add_once(std::vector<std::string>& list, const std::string& e) {
  if (std::find(list.begin(), list.end(), e) == list.end()) list.push_back(e);
}

}  // namespace

MedialDatabase medial_database(const MedialSummary& summary) {
  MedialDatabase db;
  db.volume_id = summary.volume_id;
  for (std::size_t i = 0; i < summary.sheets.size(); ++i) {
    const auto& s = summary.sheets[i];
    MedialFaceRecord f;
    f.id = int(i) + 1;
    bound(f, s.triangles);
    if (s.triangles.empty()) f.centre = s.centre;
    f.defining = {s.entity_a, s.entity_b};
    f.flap = s.flap;
    db.faces.push_back(f);
    for (const auto& e : f.defining) db.of_brep[e].faces.push_back(f.id);
  }
  std::vector<char> kind(summary.curves.size(), 0);
  for (const auto& j : summary.junctions) kind[j.curve] = j.kind;
  for (std::size_t i = 0; i < summary.curves.size(); ++i) {
    const auto& c = summary.curves[i];
    MedialCurveRecord r;
    r.id = int(i) + 1;
    bound(r, c.polyline);
    r.defining = c.entities;
    r.valence = c.valence;
    r.junction = kind[i];
    for (int s : c.sheets) {
      r.faces.push_back(s + 1);
      db.faces[s].curves.push_back(r.id);
    }
    db.curves.push_back(r);
    for (const auto& e : r.defining) db.of_brep[e].curves.push_back(r.id);
  }
  for (const auto& g : summary.groups) {
    MedialGroupRecord r;
    r.id = g.id;
    r.kind = g.kind;
    std::vector<std::array<double, 3>> corners;
    for (int s : g.sheets) {
      r.faces.push_back(s + 1);
      db.faces[s].group = g.id;
      const auto& b = db.faces[s].bbox;
      corners.push_back({b[0], b[1], b[2]}), corners.push_back({b[3], b[4], b[5]});
      for (const auto& e : db.faces[s].defining) add_once(r.defining, e);
    }
    bound(r, corners);
    double area = 0;  // its centre: its faces' centres weighted by their areas
    r.centre = {};
    for (int s : g.sheets) area += summary.sheets[s].area;
    for (int s : g.sheets)
      for (int k = 0; k < 3; ++k) r.centre[k] += area > 0 ? summary.sheets[s].centre[k] * summary.sheets[s].area / area : 0;
    db.groups.push_back(r);
  }
  return db;
}

}  // namespace hexpen::core
