#include "core/medial_voronoi.hpp"

// CGAL only here (and never with OpenCASCADE in the same translation unit).
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <span>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/grid_key.hpp"
#include "core/on_threads.hpp"

namespace hexpen::core {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
// Parallel_tag: the triangulation is built on every core (TBB); it is the same triangulation
// however many threads build it, but its cells lie in memory in a different order each time,
// so everything below goes by a canonical order of the cells, never by CGAL's.
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb, CGAL::Parallel_tag>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
using Point = K::Point_3;
using Vec = K::Vector_3;

constexpr double kInscribed = 0.8;  // (p - c) . n_p >= 0.8 r at each face sample of a kept ball

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

std::uint64_t pair_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// A junction between the same entities can break where a four-entity cell or a dropped ball
// interrupts its chain of Voronoi edges: pieces whose ends meet within `gap` are one curve.
// Only curves of the same entities can join, so each such set is joined on its own (a few
// pieces, where a scan of every pair of curves after every join took a tenth of a second on
// i07o_m7), in the curves' order; the curves left keep their order.
void join_broken_curves(std::vector<MedialCurve>& curves, double gap) {
  std::map<std::vector<int>, std::vector<std::size_t>> same_entities;
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (!curves[i].polyline.empty()) same_entities[curves[i].labels].push_back(i);
  std::vector<bool> joined_away(curves.size(), false);
  auto reverse = [](MedialCurve& c) {
    std::reverse(c.polyline.begin(), c.polyline.end());
    for (auto& t : c.touching) std::reverse(t.begin(), t.end());
  };
  for (auto& [labels, members] : same_entities)
    for (bool joined = true; joined;) {
      joined = false;
      for (std::size_t x = 0; x < members.size() && !joined; ++x)
        for (std::size_t y = x + 1; y < members.size() && !joined; ++y) {
          auto &a = curves[members[x]], &b = curves[members[y]];
          // Orient a to end, and b to start, at the nearest pair of ends.
          if (distance(a.polyline.front(), b.polyline.front()) <= gap) reverse(a);
          else if (distance(a.polyline.front(), b.polyline.back()) <= gap) reverse(a), reverse(b);
          else if (distance(a.polyline.back(), b.polyline.back()) <= gap) reverse(b);
          else if (distance(a.polyline.back(), b.polyline.front()) > gap) continue;
          a.polyline.insert(a.polyline.end(), b.polyline.begin(), b.polyline.end());
          for (std::size_t k = 0; k < a.touching.size(); ++k)
            a.touching[k].insert(a.touching[k].end(), b.touching[k].begin(), b.touching[k].end());
          std::set<int> sheets(a.sheets.begin(), a.sheets.end());
          sheets.insert(b.sheets.begin(), b.sheets.end());
          a.sheets.assign(sheets.begin(), sheets.end());
          a.valence = int(a.sheets.size());
          a.segments += b.segments, a.length += b.length;
          joined_away[members[y]] = true;
          members.erase(members.begin() + std::ptrdiff_t(y));
          joined = true;
        }
    }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (!joined_away[i]) {
      if (kept != i) curves[kept] = std::move(curves[i]);
      ++kept;
    }
  curves.resize(kept);
}

// Visits the entries of per-thread lists in their owners' order (each list's `owners` ascending),
// as emit(list, index): the same entries in the same order however many threads made them.
template <class List, class Emit>
void in_owner_order(const std::vector<List>& lists, Emit&& emit) {
  std::size_t total = 0;
  for (const auto& l : lists) total += l.owners.size();
  std::vector<std::size_t> next(lists.size(), 0);
  for (std::size_t done = 0; done < total; ++done) {
    std::size_t best = lists.size();
    for (std::size_t p = 0; p < lists.size(); ++p)
      if (next[p] < lists[p].owners.size() &&
          (best == lists.size() || lists[p].owners[next[p]] < lists[best].owners[next[best]]))
        best = p;
    emit(lists[best], next[best]++);
  }
}

}  // namespace

MedialResult medial_from_samples(const std::vector<BoundarySample>& samples,
                                 const std::map<int, std::vector<int>>& faces_of_edge,
                                 const std::set<std::pair<int, int>>& meeting_at_boundary, double h,
                                 unsigned threads) {
  const unsigned parts = thread_parts(threads);
  const tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism, parts);
  MedialResult result;
  result.samples = samples.size();
  std::vector<std::pair<Point, int>> points;
  points.reserve(samples.size());
  for (int i = 0; i < int(samples.size()); ++i)
    points.push_back({Point(samples[i].point[0], samples[i].point[1], samples[i].point[2]), i});
  // Of samples at one point (concave edges meeting at a vertex both sample it: 21 in i08o_m8)
  // the triangulation keeps whichever it meets first, and the parallel one meets them in no set
  // order, so its vertex's label changed from run to run. The lowest index is kept instead.
  std::sort(points.begin(), points.end());  // by point (x, y, z), then index
  points.erase(std::unique(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first == y.first; }),
               points.end());
  CGAL::Bbox_3 bbox;
  for (const auto& p : points) bbox += p.first.bbox();
  Delaunay::Lock_data_structure locks(bbox, 50);  // CGAL's suggested grid of 50^3 locks
  Delaunay dt(points.begin(), points.end(), &locks);

  // Cells whose circumscribed ball is (nearly) inscribed in the solid: the medial balls.
  struct Ball {
    Point centre;
    double radius = 0;
  };
  // Each cell's ball on two threads (a radius of -1 for a cell not kept), then numbered in the
  // canonical order of the kept cells: by their samples' indices, lowest first.
  std::vector<Delaunay::Cell_handle> cells;
  cells.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) cells.push_back(c);
  result.cells = cells.size();
  // A cell's vertex slots in the order of their samples' indices: the slots themselves depend
  // on how the triangulation was built.
  auto slots_of = [](Delaunay::Cell_handle c) {
    std::array<int, 4> slot{0, 1, 2, 3};
    std::sort(slot.begin(), slot.end(), [&](int a, int b) { return c->vertex(a)->info() < c->vertex(b)->info(); });
    return slot;
  };
  std::vector<Ball> ball_of(cells.size());
  std::vector<std::array<int, 4>> key_of(cells.size());  // a cell's samples' indices, ascending
  auto balls_of_cells = [&](unsigned part) {
    for (std::size_t k = part; k < cells.size(); k += parts) {
      const auto c = cells[k];
      const auto slot = slots_of(c);  // the centre's rounding follows the corners' order
      const Point centre = CGAL::circumcenter(c->vertex(slot[0])->point(), c->vertex(slot[1])->point(),
                                              c->vertex(slot[2])->point(), c->vertex(slot[3])->point());
      const double r = std::sqrt(CGAL::squared_distance(centre, c->vertex(slot[0])->point()));
      bool inscribed = true;
      for (int i = 0; i < 4 && inscribed; ++i) {
        const auto& s = samples[c->vertex(i)->info()];
        if (s.on_edge) continue;
        const Vec d = c->vertex(i)->point() - centre;
        inscribed = d.x() * s.normal[0] + d.y() * s.normal[1] + d.z() * s.normal[2] >= kInscribed * r;
      }
      ball_of[k] = {centre, inscribed ? r : -1};
      for (int i = 0; i < 4; ++i) key_of[k][i] = c->vertex(slot[i])->info();
    }
  };
  on_threads(parts, balls_of_cells);
  // The kept cells sorted by their keys: bucketed by their lowest sample, then sorted within
  // each bucket (a few cells).
  std::vector<std::size_t> bucket_start(samples.size() + 1, 0);
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (ball_of[k].radius >= 0) ++bucket_start[key_of[k][0] + 1];
  std::partial_sum(bucket_start.begin(), bucket_start.end(), bucket_start.begin());
  std::vector<std::size_t> order(bucket_start.back());
  {
    std::vector<std::size_t> next(bucket_start.begin(), bucket_start.end() - 1);
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (ball_of[k].radius >= 0) order[next[key_of[k][0]]++] = k;
  }
  for (std::size_t b = 0; b + 1 < bucket_start.size(); ++b)
    std::sort(order.begin() + bucket_start[b], order.begin() + bucket_start[b + 1],
              [&](std::size_t x, std::size_t y) { return key_of[x] < key_of[y]; });
  std::vector<Ball> balls;
  std::vector<Delaunay::Cell_handle> cell_of_ball;  // the kept cells in their balls' order
  balls.reserve(order.size()), cell_of_ball.reserve(order.size());
  for (auto& c : cells) c->info() = -1;
  for (std::size_t k : order) {
    cells[k]->info() = int(balls.size());
    balls.push_back(ball_of[k]);
    cell_of_ball.push_back(cells[k]);
  }
  std::vector<Ball>().swap(ball_of);
  std::vector<std::array<int, 4>>().swap(key_of);
  result.kept_cells = balls.size();
  auto kept = [&](Delaunay::Cell_handle c) { return !dt.is_infinite(c) && c->info() >= 0; };
  auto label = [&](Delaunay::Vertex_handle v) { return samples[v->info()].label; };
  std::unordered_set<std::uint64_t> face_and_edge;  // label pairs of a face and one of its own edges
  for (const auto& [edge, faces] : faces_of_edge)
    for (int face : faces) face_and_edge.insert(pair_key(edge, face));
  auto own_edge = [&](int a, int b) { return face_and_edge.count(pair_key(a, b)) > 0; };

  // Medial facets: Delaunay edges between different entities (or opposite sides of one curved
  // face) whose whole ring of cells is kept. Each is the polygon of its ring's centres. An edge
  // is taken from its owner, the kept cell round it with the lowest ball index (the first met in
  // the cells' order), so each is met once without a set of those seen, and the cells can be
  // shared out among threads (on i07o_m7, 2 threads: 1.2 -> 0.7 s with the merge).
  struct Facet {
    int a, b;  // labels
    double area = 0, rmin = 0, rmax = 0;
    Point centre;
    std::size_t ring_begin = 0, ring_size = 0;  // its ball centres in its list's `rings`
    std::uint64_t edge = 0;                     // pair_key of its Delaunay edge's samples
    const Point* ring = nullptr;                // its ball centres, once the lists are merged
  };
  static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  struct FacetList {
    std::vector<Facet> facets;
    std::vector<Point> rings;
    std::vector<int> owners;  // the owner cell's ball index of each facet, for merging in order
  };
  auto facets_of_cells = [&](unsigned part, FacetList& out) {
    for (std::size_t own = part; own < cell_of_ball.size(); own += parts) {
      const auto cell = cell_of_ball[own];
      const auto slot = slots_of(cell);
      for (const auto& [e0, e1] : kEdge) {
        const int i0 = slot[e0], i1 = slot[e1];
        const auto v0 = cell->vertex(i0), v1 = cell->vertex(i1);
        const int la = label(v0), lb = label(v1);
        const auto &s0 = samples[v0->info()], &s1 = samples[v1->info()];
        if (la == lb) {
          if (s0.on_edge || s1.on_edge) continue;
          const double dot = s0.normal[0] * s1.normal[0] + s0.normal[1] * s1.normal[1] + s0.normal[2] * s1.normal[2];
          if (dot >= -0.5) continue;
        } else if (own_edge(la, lb)) {
          continue;
        }
        const Delaunay::Edge e(cell, i0, i1);
        bool owner = true;
        std::size_t ring_size = 0;
        auto circ = dt.incident_cells(e), done = circ;
        do {
          if (!kept(circ) || circ->info() < int(own)) owner = false;
          ++ring_size;
        } while (owner && ++circ != done);
        if (!owner || ring_size < 3) continue;
        Facet f{std::min(la, lb), std::max(la, lb), 0, 1e300, 0, CGAL::ORIGIN, out.rings.size(), ring_size,
                pair_key(v0->info(), v1->info())};
        Vec mid(0, 0, 0);
        circ = dt.incident_cells(e), done = circ;
        do {
          const auto& ball = balls[circ->info()];
          out.rings.push_back(ball.centre);
          mid = mid + (ball.centre - CGAL::ORIGIN);
          f.rmin = std::min(f.rmin, ball.radius), f.rmax = std::max(f.rmax, ball.radius);
        } while (++circ != done);
        const Point* ring = out.rings.data() + f.ring_begin;
        Vec area(0, 0, 0);
        for (std::size_t i = 1; i + 1 < ring_size; ++i) area = area + CGAL::cross_product(ring[i] - ring[0], ring[i + 1] - ring[0]);
        f.area = 0.5 * std::sqrt(area.squared_length());
        f.centre = CGAL::ORIGIN + mid / double(ring_size);
        out.facets.push_back(f);
        out.owners.push_back(int(own));
      }
    }
  };
  std::vector<FacetList> lists(parts);
  on_threads(parts, [&](unsigned part) { facets_of_cells(part, lists[part]); });
  std::vector<Facet> facets;  // their rings stay in the lists
  {
    std::size_t total = 0;
    for (const auto& l : lists) total += l.facets.size();
    facets.reserve(total);
  }
  in_owner_order(lists, [&](const FacetList& list, std::size_t i) {
    facets.push_back(list.facets[i]);
    facets.back().ring = list.rings.data() + facets.back().ring_begin;
  });
  std::unordered_map<std::uint64_t, int> facet_of_edge;  // by sample indices
  facet_of_edge.reserve(facets.size());
  for (int i = 0; i < int(facets.size()); ++i) facet_of_edge.emplace(facets[i].edge, i);

  // Sheets: facets of one label pair joined across the Voronoi edges they share (a Delaunay
  // triangle holding both edges, between two kept cells).
  UnionFind sheets(facets.size());
  struct Junction {
    std::array<int, 3> facets;  // -1 where the triangle's edge is no medial facet
    std::array<int, 3> labels;
    Delaunay::Cell_handle cells[2];
    std::array<int, 3> samples;  // the triangle's corners: where its balls touch the boundary
  };
  // Each triangle between two kept cells once, from the cell with the lower ball index (CGAL's
  // facet iterator goes by the cells' addresses, which change from run to run, and with them the
  // junctions' order and the curves' numbers). The cells are shared out among the threads as for
  // the facets; the junctions are merged back in their cells' order.
  struct TriangleList {
    std::vector<std::pair<int, int>> unite;  // facets of one sheet across a triangle
    std::vector<Junction> junctions;
    std::vector<int> owners;  // the ball index of each junction's first cell
  };
  auto triangles_of_cells = [&](unsigned part, TriangleList& out) {
    for (std::size_t own = part; own < cell_of_ball.size(); own += parts) {
      const auto cell = cell_of_ball[own];
      const auto slot = slots_of(cell);
      for (int opposite : slot) {
        const auto other = cell->neighbor(opposite);
        if (!kept(other) || other->info() < int(own)) continue;
        std::array<Delaunay::Vertex_handle, 3> v;
        for (int i = 0, k = 0; i < 4; ++i)
          if (slot[i] != opposite) v[k++] = cell->vertex(slot[i]);
        std::array<int, 3> e;
        for (int i = 0; i < 3; ++i) {
          const auto it = facet_of_edge.find(pair_key(v[i]->info(), v[(i + 1) % 3]->info()));
          e[i] = it == facet_of_edge.end() ? -1 : it->second;
        }
        for (int i = 0; i < 3; ++i)
          for (int j = i + 1; j < 3; ++j)
            if (e[i] >= 0 && e[j] >= 0 && facets[e[i]].a == facets[e[j]].a && facets[e[i]].b == facets[e[j]].b)
              out.unite.push_back({e[i], e[j]});
        std::array<int, 3> l{label(v[0]), label(v[1]), label(v[2])};
        if (l[0] != l[1] && l[1] != l[2] && l[0] != l[2]) {
          out.junctions.push_back({e, l, {cell, other}, {v[0]->info(), v[1]->info(), v[2]->info()}});
          out.owners.push_back(int(own));
        }
      }
    }
  };
  std::vector<TriangleList> triangle_lists(parts);
  on_threads(parts, [&](unsigned part) { triangles_of_cells(part, triangle_lists[part]); });
  // Which facets share a sheet does not depend on the order they are joined in.
  for (const auto& l : triangle_lists)
    for (const auto& [a, b] : l.unite) sheets.unite(a, b);
  std::vector<Junction> junctions;
  in_owner_order(triangle_lists, [&](const TriangleList& list, std::size_t i) { junctions.push_back(list.junctions[i]); });
  // Pieces of one sheet parted by a seam of cells whose balls were not inscribed enough (two
  // samplings in twelve parted one of the L-block's (face, concave curve) sheets) are joined where
  // their facets' centres come within 2h: two sheets of the same entities closer than that are
  // below what the sampling can tell apart.
  {
    // The facets by label pair (then index): each pair's run of them in turn.
    std::vector<int> by_pair(facets.size());
    std::iota(by_pair.begin(), by_pair.end(), 0);
    std::sort(by_pair.begin(), by_pair.end(), [&](int x, int y) {
      return std::tie(facets[x].a, facets[x].b, x) < std::tie(facets[y].a, facets[y].b, y);
    });
    const double gap = 2 * h;
    for (std::size_t run = 0, end = 0; run < by_pair.size(); run = end) {
      end = run + 1;
      while (end < by_pair.size() && facets[by_pair[end]].a == facets[by_pair[run]].a &&
             facets[by_pair[end]].b == facets[by_pair[run]].b)
        ++end;
      const std::span<const int> members(by_pair.data() + run, end - run);
      std::set<int> roots;
      for (int f : members) roots.insert(sheets.find(f));
      if (roots.size() < 2) continue;
      std::unordered_map<std::uint64_t, std::vector<std::pair<int, Point>>> grid;  // cube -> (facet, centre)
      for (int f : members) {
        const Point& p = facets[f].centre;
        const std::array<double, 3> at{p.x(), p.y(), p.z()};
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const auto it = grid.find(grid_key(at, gap, dx, dy, dz));
              if (it == grid.end()) continue;
              for (const auto& [g, q] : it->second)
                if (sheets.find(g) != sheets.find(f) && CGAL::squared_distance(p, q) < gap * gap) sheets.unite(g, f);
            }
        grid[grid_key(at, gap)].push_back({f, p});
      }
    }
  }
  std::vector<int> sheet_index(facets.size(), -1);  // by the facets' root
  std::vector<MedialSheet> all_sheets;
  for (int i = 0; i < int(facets.size()); ++i) {
    int& index = sheet_index[sheets.find(i)];
    if (index < 0) {
      index = int(all_sheets.size());
      all_sheets.push_back({facets[i].a, facets[i].b, 0, 0, 1e300, 0, {0, 0, 0}, false, {}});
    }
    auto& s = all_sheets[index];
    s.facets += 1;
    s.area += facets[i].area;
    s.min_radius = std::min(s.min_radius, facets[i].rmin), s.max_radius = std::max(s.max_radius, facets[i].rmax);
    for (int c = 0; c < 3; ++c) s.centre[c] += facets[i].area * (facets[i].centre[c]);
    const Point* ring = facets[i].ring;
    auto corner = [](const Point& p) { return std::array<float, 3>{float(p.x()), float(p.y()), float(p.z())}; };
    for (std::size_t k = 1; k + 1 < facets[i].ring_size; ++k)
      s.triangles.insert(s.triangles.end(), {corner(ring[0]), corner(ring[k]), corner(ring[k + 1])});
  }
  // Sheets smaller than a few h^2 are sampling noise. A flap reaches the boundary at a convex
  // edge: its faces meet there (the test that holds however coarse the sampling), or its balls
  // shrink to the sampling scale. (A rule on the radii alone, under half the largest, took the
  // sheets between a hole and the faces above and below it, whose balls stay the gap's half, for
  // flaps.)
  std::vector<int> final_index(all_sheets.size(), -1);
  for (std::size_t i = 0; i < all_sheets.size(); ++i) {
    auto& s = all_sheets[i];
    if (s.area < 4 * h * h) continue;
    for (auto& c : s.centre) c /= s.area;
    s.flap = meeting_at_boundary.count(std::minmax(s.label_a, s.label_b)) > 0 || s.min_radius < 1.5 * h;
    final_index[i] = int(result.sheets.size());
    result.sheets.push_back(std::move(s));
  }
  auto sheet_of_facet = [&](int facet) { return facet < 0 ? -1 : final_index[sheet_index[sheets.find(facet)]]; };

  // Junction curves: Voronoi edges of three-label triangles, joined through the cells they share.
  std::map<std::pair<std::array<int, 3>, int>, int> curve_of;  // (labels, cell) -> junction
  UnionFind curves(junctions.size());
  for (int j = 0; j < int(junctions.size()); ++j) {
    auto labels = junctions[j].labels;
    std::sort(labels.begin(), labels.end());
    for (auto c : junctions[j].cells) {
      auto [it, fresh] = curve_of.try_emplace({labels, c->info()}, j);
      if (!fresh) curves.unite(j, it->second);
    }
  }
  std::map<int, MedialCurve> by_root;
  std::map<int, std::set<int>> sheets_around;
  for (int j = 0; j < int(junctions.size()); ++j) {
    auto& c = by_root[curves.find(j)];
    if (c.labels.empty()) {
      c.labels.assign(junctions[j].labels.begin(), junctions[j].labels.end());
      std::sort(c.labels.begin(), c.labels.end());
    }
    ++c.segments;
    const auto& b0 = balls[junctions[j].cells[0]->info()], &b1 = balls[junctions[j].cells[1]->info()];
    c.length += std::sqrt(CGAL::squared_distance(b0.centre, b1.centre));
    for (int f : junctions[j].facets)
      if (int s = sheet_of_facet(f); s >= 0) sheets_around[curves.find(j)].insert(s);
  }
  std::map<int, std::vector<int>> segments_of;
  for (int j = 0; j < int(junctions.size()); ++j) segments_of[curves.find(j)].push_back(j);
  for (auto& [root, c] : by_root) {
    c.valence = int(sheets_around[root].size());
    c.sheets.assign(sheets_around[root].begin(), sheets_around[root].end());
    if (c.length < 2 * h || c.valence < 2) continue;
    // Its segments in order: a walk from one end over the balls they join.
    const auto& segments = segments_of[root];
    std::map<int, std::vector<std::pair<int, int>>> next;  // ball -> (segment, ball beyond)
    for (int j : segments) {
      const int a = junctions[j].cells[0]->info(), b = junctions[j].cells[1]->info();
      next[a].push_back({j, b}), next[b].push_back({j, a});
    }
    std::set<int> used;
    c.touching.assign(c.labels.size(), {});
    auto point = [](const Point& p) { return std::array<double, 3>{p.x(), p.y(), p.z()}; };
    while (used.size() < segments.size()) {
      int at = -1;  // the start: an end of the unwalked part (any ball of it on a loop)
      for (const auto& [ball, list] : next) {
        const auto unused = std::count_if(list.begin(), list.end(), [&](auto s) { return !used.count(s.first); });
        if (unused > 0 && (at < 0 || unused == 1)) at = ball;
        if (unused == 1) break;
      }
      c.polyline.push_back(point(balls[at].centre));
      for (bool moved = true; moved;) {
        moved = false;
        for (auto [j, beyond] : next[at]) {
          if (used.count(j)) continue;
          used.insert(j);
          for (int s : junctions[j].samples) {
            const auto k = std::find(c.labels.begin(), c.labels.end(), samples[s].label) - c.labels.begin();
            if (k == std::ptrdiff_t(c.labels.size())) continue;
            auto& sites = c.touching[k];
            if (sites.empty() || sites.back() != samples[s].point) sites.push_back(samples[s].point);
          }
          at = beyond;
          c.polyline.push_back(point(balls[at].centre));
          moved = true;
          break;
        }
      }
    }
    result.curves.push_back(c);
  }
  join_broken_curves(result.curves, 3 * h);

  // Medial vertices: kept cells touching four entities, clustered by their labels and adjacency.
  std::vector<Delaunay::Cell_handle> four;
  for (const auto c : cell_of_ball) {
    std::array<int, 4> l{label(c->vertex(0)), label(c->vertex(1)), label(c->vertex(2)), label(c->vertex(3))};
    std::sort(l.begin(), l.end());
    if (std::adjacent_find(l.begin(), l.end()) == l.end()) four.push_back(c);
  }
  std::map<Delaunay::Cell_handle, int> index_of;
  for (int i = 0; i < int(four.size()); ++i) index_of[four[i]] = i;
  UnionFind vertex_sets(four.size());
  for (int i = 0; i < int(four.size()); ++i)
    for (int k = 0; k < 4; ++k) {
      const auto it = index_of.find(four[i]->neighbor(k));
      if (it != index_of.end()) vertex_sets.unite(i, it->second);
    }
  // Numbered in the order of their first cells (a set's root depends on the order the cells'
  // neighbours were joined in, which follows how the triangulation was built).
  std::vector<int> cluster_of_root(four.size(), -1), members;
  for (int i = 0; i < int(four.size()); ++i) {
    int& index = cluster_of_root[vertex_sets.find(i)];
    if (index < 0) index = int(result.vertices.size()), result.vertices.emplace_back(), members.push_back(0);
    auto& v = result.vertices[index];
    std::set<int> l(v.labels.begin(), v.labels.end());
    for (int k = 0; k < 4; ++k) l.insert(label(four[i]->vertex(k)));
    v.labels.assign(l.begin(), l.end());
    const auto& b = balls[four[i]->info()].centre;
    v.radius = std::max(v.radius, balls[four[i]->info()].radius);
    const int n = ++members[index];
    for (int c = 0; c < 3; ++c) v.point[c] += (b[c] - v.point[c]) / n;
  }
  return result;
}

}  // namespace hexpen::core
