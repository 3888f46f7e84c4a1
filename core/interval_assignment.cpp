#include "core/interval_assignment.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <GCPnts_AbscissaPoint.hxx>

#include <cmath>
#include <limits>
#include <map>

#include "core/quad_mesher.hpp"

namespace hexpen::core {

int Intervals::of(const TopoDS_Edge& edge) const {
  const auto it = assigned_.find(edge.TShape().get());
  return it != assigned_.end() ? it->second : edge_intervals(edge, size_);
}

int Intervals::of(const std::vector<TopoDS_Edge>& edges) const {
  int n = 0;
  for (const auto& e : edges) n += of(e);
  return n;
}

void Intervals::set(const TopoDS_Edge& edge, int intervals) { assigned_[edge.TShape().get()] = intervals; }

namespace {

// Meets every constraint, or says it cannot (within a round cap). An unmet constraint moves one
// curve by two segments (counts stay even): the coarsest of its smaller side up, or the finest of
// its larger side down, whichever leaves that curve's segments nearer the size (a hole's two
// half circles, 22 + 22, against its full circle's 46: the circle goes to 44, rather than one
// half to 24). No curve goes over four times its own rule, nor under its turning's count or to
// segments over 1.5 times the size: a set that can be met no other way (a = b and a = b + c)
// would otherwise run away. Each curve moves one way
// only, so it ends.
bool meet(Intervals& intervals, const std::vector<const EqualIntervals*>& constraints,
          std::map<const TopoDS_TShape*, double>& length) {
  auto length_of = [&](const TopoDS_Edge& e) {
    auto [it, fresh] = length.try_emplace(e.TShape().get(), 0.0);
    if (fresh) {
      BRepAdaptor_Curve curve(e);
      it->second = GCPnts_AbscissaPoint::Length(curve);
    }
    return it->second;
  };
  const double size = intervals.size();
  // A curve, once moved, moves only the same way again: without it two constraints can pass a
  // curve up and down between them for ever.
  std::map<const TopoDS_TShape*, int> way;
  auto may = [&](const TopoDS_Edge& e, int step) {
    const auto it = way.find(e.TShape().get());
    return it == way.end() || it->second == step;
  };
  // The fewest a curve may have: two, and its turning's (at an infinite size, the rule counts
  // only that), so a hole stays round.
  auto fewest = [&](const TopoDS_Edge& e) { return edge_intervals(e, std::numeric_limits<double>::infinity()); };
  auto off_size = [&](const TopoDS_Edge& e, int n) { return std::abs(std::log(length_of(e) / n / size)); };
  // Each round moves one curve of each unmet constraint; a chain of constraints settles in
  // about as many rounds as it is long.
  const int rounds = 64 + 4 * int(constraints.size());
  for (int round = 0; round < rounds; ++round) {
    bool met = true;
    for (const auto* c : constraints) {
      const int a = intervals.of(c->a), b = intervals.of(c->b);
      if (a == b) continue;
      met = false;
      const auto& smaller = a < b ? c->a : c->b;
      const auto& larger = a < b ? c->b : c->a;
      const TopoDS_Edge *up = nullptr, *down = nullptr;
      for (const auto& e : smaller)
        if (may(e, +2) && intervals.of(e) + 2 <= 4 * edge_intervals(e, size) &&
            (!up || length_of(e) / intervals.of(e) > length_of(*up) / intervals.of(*up)))
          up = &e;
      for (const auto& e : larger)
        if (may(e, -2) && intervals.of(e) - 2 >= fewest(e) && length_of(e) / (intervals.of(e) - 2) <= 1.5 * size &&
            (!down || length_of(e) / intervals.of(e) < length_of(*down) / intervals.of(*down)))
          down = &e;
      if (!up && !down) return false;
      const bool raise = up && (!down || off_size(*up, intervals.of(*up) + 2) <= off_size(*down, intervals.of(*down) - 2));
      const TopoDS_Edge& moved = raise ? *up : *down;
      const int step = raise ? +2 : -2;
      intervals.set(moved, intervals.of(moved) + step);
      way[moved.TShape().get()] = step;
    }
    if (met) return true;
  }
  return false;
}

}  // namespace

int assign_intervals(Intervals& intervals, const std::vector<EqualIntervals>& constraints) {
  std::map<const TopoDS_TShape*, double> length;
  std::vector<const EqualIntervals*> all;
  for (const auto& c : constraints) all.push_back(&c);
  if (Intervals trial = intervals; meet(trial, all, length)) {
    intervals = std::move(trial);
    return 0;
  }
  // Some cannot be met together: keep each that can be with those kept before it.
  std::vector<const EqualIntervals*> kept;
  Intervals best = intervals;
  for (const auto* c : all) {
    kept.push_back(c);
    if (Intervals trial = intervals; meet(trial, kept, length))
      best = std::move(trial);
    else
      kept.pop_back();
  }
  intervals = std::move(best);
  return int(all.size() - kept.size());
}

void spread_intervals(Intervals& intervals, const std::vector<TopoDS_Edge>& parts, int total) {
  if (parts.size() == 1) return intervals.set(parts[0], total);
  if (parts.empty() || total < 2 * int(parts.size())) return;
  std::vector<double> length;
  double sum = 0;
  for (const auto& e : parts) {
    BRepAdaptor_Curve curve(e);
    length.push_back(GCPnts_AbscissaPoint::Length(curve));
    sum += length.back();
  }
  if (!(sum > 0)) return;
  std::vector<int> n;
  int given = 0;
  for (double l : length) given += n.emplace_back(std::max(2, 2 * int(std::lround(total / 2.0 * l / sum))));
  // Even it out two at a time on the part furthest from its share.
  while (given != total) {
    const int step = given < total ? 2 : -2;
    std::size_t pick = parts.size();
    double worst = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (step < 0 && n[i] <= 2) continue;
      const double off = (step > 0 ? 1 : -1) * (total * length[i] / sum - n[i]);
      if (pick == parts.size() || off > worst) pick = i, worst = off;
    }
    if (pick == parts.size()) return;
    n[pick] += step, given += step;
  }
  for (std::size_t i = 0; i < parts.size(); ++i) intervals.set(parts[i], n[i]);
}

}  // namespace hexpen::core
