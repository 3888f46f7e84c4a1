#include "core/medial_grouping.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace hexpen::core {
namespace {

void add_once(std::vector<std::string>& side, const std::string& e) {
  if (std::find(side.begin(), side.end(), e) == side.end()) side.push_back(e);
}

// Each sheet's first defining entity is a source, its second a target, oriented so that the
// group's largest sheet's surface is a source.
void sides_of_sweep(const std::vector<MedialSheetInfo>& sheets, MedialGroup& g) {
  const auto& first = sheets[g.sheets.front()];
  std::string source = first.entity_a, target = first.entity_b;
  if (source.rfind("surface ", 0) != 0) std::swap(source, target);
  for (int i : g.sheets) {
    const bool swapped = sheets[i].entity_b == source || sheets[i].entity_a == target;
    add_once(g.source_faces, swapped ? sheets[i].entity_b : sheets[i].entity_a);
    add_once(g.target_faces, swapped ? sheets[i].entity_a : sheets[i].entity_b);
  }
}

void add_surfaces(std::vector<std::string>& out, const MedialSheetInfo& sheet) {
  for (const auto* e : {&sheet.entity_a, &sheet.entity_b}) add_once(out, *e);
}

std::vector<MedialGroup> two_manifold_groups(const MedialSummary& summary, const SurfaceRuns& runs) {
  const auto& sheets = summary.sheets;
  // smooth: the trimmed MO's own valence-2 curves; over_flaps: two trimmed sheets and flaps.
  std::vector<std::vector<int>> smooth(sheets.size()), over_flaps(sheets.size());
  for (const auto& c : summary.curves) {
    std::vector<int> trimmed;
    for (int s : c.sheets)
      if (!sheets[s].flap) trimmed.push_back(s);
    if (trimmed.size() != 2) continue;
    auto& across = c.valence == 2 && c.sheets.size() == 2 ? smooth : over_flaps;
    across[trimmed[0]].push_back(trimmed[1]), across[trimmed[1]].push_back(trimmed[0]);
  }
  std::vector<int> order;
  for (int i = 0; i < int(sheets.size()); ++i)
    if (!sheets[i].flap) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sheets[a].area > sheets[b].area; });
  std::vector<bool> grouped(sheets.size(), false);
  std::vector<MedialGroup> groups;
  for (int seed : order) {
    if (grouped[seed]) continue;
    MedialGroup g;
    std::vector<std::string> surfaces;  // that define the group's sheets
    add_surfaces(surfaces, sheets[seed]);
    std::vector<int> queue{seed};
    grouped[seed] = true;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      g.sheets.push_back(queue[k]);
      for (int next : smooth[queue[k]])
        if (!grouped[next]) grouped[next] = true, queue.push_back(next), add_surfaces(surfaces, sheets[next]);
      if (runs.empty()) continue;
      for (int next : over_flaps[queue[k]]) {
        if (grouped[next]) continue;
        auto with = surfaces;
        add_surfaces(with, sheets[next]);
        if (!common_run(runs, with)) continue;
        grouped[next] = true, queue.push_back(next), surfaces = std::move(with), g.round_a_feature = true;
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

// A group round a feature is swept along the direction its surfaces run, from the planar
// surfaces about it facing back to those facing along (when there are both).
void sweep_round_the_feature(const MedialSummary& summary, const SurfaceRuns& runs, MedialGroup& g) {
  std::vector<std::string> surfaces;
  for (int s : g.sheets) add_surfaces(surfaces, summary.sheets[s]);
  const auto along = common_run(runs, surfaces);
  if (!along) return;
  const std::set<int> mine(g.sheets.begin(), g.sheets.end());
  std::vector<std::string> back, ahead;
  for (const auto& c : summary.curves) {
    if (std::none_of(c.sheets.begin(), c.sheets.end(), [&](int s) { return mine.count(s) > 0; })) continue;
    for (const auto& e : c.entities) {
      const auto run = runs.find(e);
      if (run == runs.end() || run->second.kind != SurfaceRun::Kind::Plane) continue;
      const auto& n = run->second.direction;
      const double facing = n[0] * (*along)[0] + n[1] * (*along)[1] + n[2] * (*along)[2];
      if (std::abs(facing) > 1 - 1e-6) add_once(facing < 0 ? back : ahead, e);
    }
  }
  if (back.empty() || ahead.empty()) return;
  g.source_faces = back, g.target_faces = ahead, g.sweep_direction = *along;
}

}  // namespace

std::optional<std::array<double, 3>> common_run(const SurfaceRuns& runs, const std::vector<std::string>& surfaces) {
  using V = std::array<double, 3>;
  auto dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const V& a, const V& b) {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  constexpr double kSquare = 1e-6;  // |cos| under this: square
  std::vector<V> normals;
  std::optional<V> axis;
  for (const auto& e : surfaces) {
    const auto run = runs.find(e);
    if (run == runs.end() || run->second.kind == SurfaceRun::Kind::Other) return std::nullopt;
    const V& d = run->second.direction;
    if (run->second.kind == SurfaceRun::Kind::Plane) normals.push_back(d);
    else if (axis && std::abs(dot(*axis, d)) < 1 - kSquare) return std::nullopt;
    else axis = d;
  }
  V d{};
  if (axis) {
    d = *axis;
  } else {
    for (std::size_t i = 1; i < normals.size() && dot(d, d) == 0; ++i)
      if (const V c = cross(normals[0], normals[i]); dot(c, c) > 1e-6) d = c;
    if (dot(d, d) == 0) return std::nullopt;  // parallel planes run along a whole plane of directions
  }
  const double length = std::sqrt(dot(d, d));
  for (auto& x : d) x /= length;
  for (const auto& n : normals)
    if (std::abs(dot(n, d)) > kSquare) return std::nullopt;
  return d;
}

std::vector<std::string> linking_faces(const MedialSummary& summary, const MedialGroup& group) {
  std::set<int> mine(group.sheets.begin(), group.sheets.end());
  std::vector<std::string> out;
  auto consider = [&](const std::string& e) {
    if (e.rfind("surface ", 0) != 0) return;
    for (const auto* side : {&group.source_faces, &group.target_faces})
      if (std::find(side->begin(), side->end(), e) != side->end()) return;
    add_once(out, e);
  };
  for (const auto& c : summary.curves)
    if (std::any_of(c.sheets.begin(), c.sheets.end(), [&](int s) { return mine.count(s) > 0; }))
      for (const auto& e : c.entities) consider(e);
  if (group.kind == "non_manifold")
    for (int s : group.sheets) consider(summary.sheets[s].entity_a), consider(summary.sheets[s].entity_b);
  return out;
}

void group_medial_sheets(MedialSummary& summary, const SurfaceRuns& runs) {
  auto& sheets = summary.sheets;
  for (auto& s : sheets) s.sides = 0;
  for (const auto& c : summary.curves)
    for (int s : c.sheets) ++sheets[s].sides;

  auto groups = two_manifold_groups(summary, runs);
  std::vector<int> group_of(sheets.size(), -1);
  for (int g = 0; g < int(groups.size()); ++g)
    for (int s : groups[g].sheets) group_of[s] = g;

  // Algorithm 2: the groups of the four-sided trimmed sheets around each junction of trimmed
  // valence three or more are one region, swept along the junction.
  std::vector<int> parent(groups.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int g) {
    while (parent[g] != g) g = parent[g] = parent[parent[g]];
    return g;
  };
  std::vector<std::vector<int>> n_junctions(groups.size());
  std::vector<bool> is_n(summary.curves.size(), false);
  for (int c = 0; c < int(summary.curves.size()); ++c) {
    const auto& curve = summary.curves[c];
    if (curve.trimmed_valence(sheets) < 3) continue;
    std::vector<int> four_sided;
    for (int s : curve.sheets)
      if (!sheets[s].flap && sheets[s].sides == 4) four_sided.push_back(group_of[s]);
    if (four_sided.size() < 3) continue;
    is_n[c] = true;
    for (int g : four_sided) parent[find(g)] = find(four_sided.front());
    n_junctions[four_sided.front()].push_back(c);
  }
  std::vector<int> final_of(groups.size(), -1);
  std::vector<MedialGroup> merged;
  for (int g = 0; g < int(groups.size()); ++g) {
    const int root = find(g);
    if (final_of[root] < 0) final_of[root] = int(merged.size()), merged.emplace_back();
    auto& m = merged[final_of[root]];
    m.sheets.insert(m.sheets.end(), groups[g].sheets.begin(), groups[g].sheets.end());
    m.n_junctions.insert(m.n_junctions.end(), n_junctions[g].begin(), n_junctions[g].end());
  }
  for (int i = 0; i < int(merged.size()); ++i) {
    auto& m = merged[i];
    m.id = i + 1;
    if (!m.n_junctions.empty()) {
      m.kind = "non_manifold";
      std::sort(m.n_junctions.begin(), m.n_junctions.end());
      m.n_junctions.erase(std::unique(m.n_junctions.begin(), m.n_junctions.end()), m.n_junctions.end());
    }
    sides_of_sweep(sheets, m);
    m.round_a_feature = m.kind == "two_manifold" && std::any_of(groups.begin(), groups.end(), [&](const MedialGroup& g) {
      return g.round_a_feature && g.sheets.front() == m.sheets.front();
    });
    if (m.round_a_feature) sweep_round_the_feature(summary, runs, m);
  }
  summary.groups = std::move(merged);

  // Junction kinds, from the groups of the trimmed sheets around each junction.
  summary.junctions.clear();
  for (int c = 0; c < int(summary.curves.size()); ++c) {
    std::set<int> around;
    for (int s : summary.curves[c].sheets)
      if (!sheets[s].flap) around.insert(final_of[find(group_of[s])] + 1);
    if (is_n[c]) summary.junctions.push_back({c, 'N', {around.begin(), around.end()}});
    else if (around.size() >= 2) summary.junctions.push_back({c, 'M', {around.begin(), around.end()}});
  }
}

}  // namespace hexpen::core
