#include "core/interval_assignment.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <glpk.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>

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

const std::vector<gp_Pnt>* Intervals::nodes(const TopoDS_Edge& edge) const {
  const auto it = placed_.find(edge.TShape().get());
  return it != placed_.end() ? &it->second : nullptr;
}

void Intervals::place(const TopoDS_Edge& edge, std::vector<gp_Pnt> nodes) { placed_[edge.TShape().get()] = std::move(nodes); }

namespace {

// The constraints over numbered curves, each curve's length, own rule and fewest counts worked
// out once.
struct Curve {
  TopoDS_Edge edge;
  double length;
  int rule, fewest;  // fewest: two, or its turning's (the rule at an infinite size), so a hole stays round
};
struct Problem {
  std::vector<Curve> curves;
  std::vector<std::pair<std::vector<int>, std::vector<int>>> constraints;  // by curve index
};

Problem numbered(const Intervals& intervals, const std::vector<EqualIntervals>& constraints) {
  Problem p;
  std::unordered_map<const TopoDS_TShape*, int> index;
  auto number = [&](const std::vector<TopoDS_Edge>& side) {
    std::vector<int> out;
    for (const auto& e : side) {
      auto [it, fresh] = index.try_emplace(e.TShape().get(), int(p.curves.size()));
      if (fresh) {
        BRepAdaptor_Curve curve(e);
        p.curves.push_back({e, GCPnts_AbscissaPoint::Length(curve), intervals.of(e),
                            edge_intervals(e, std::numeric_limits<double>::infinity())});
      }
      out.push_back(it->second);
    }
    return out;
  };
  for (const auto& c : constraints)
    if (!c.a.empty() && !c.b.empty()) p.constraints.emplace_back(number(c.a), number(c.b));
  return p;
}

// Meets the constraints listed in `use`, from the curves' own counts, or says it cannot (within
// a round cap). An unmet constraint moves one curve by two segments (counts stay even): the
// coarsest of its smaller side up, or the finest of its larger side down, whichever leaves that
// curve's segments nearer the size (a hole's two half circles, 22 + 22, against its full
// circle's 46: the circle goes to 44, rather than one half to 24). No curve goes over four times
// its own rule, nor under its fewest or to segments over 4 times the size: a set that can be
// met no other way (a = b and a = b + c) would otherwise run away. Each curve turns back at
// most four times, so it ends.
std::optional<std::vector<int>> meet(const Problem& p, const std::vector<int>& use, double size) {
  std::vector<int> n(p.curves.size()), way(p.curves.size(), 0), turns(p.curves.size(), 0);
  // A curve may turn back (one constraint raised it past what another, pulling it down, needs)
  // but only four times: two constraints could otherwise pass it up and down for ever. (Twice
  // was too few where two constraints pull a curve both ways before the others settle: HexMe
  // i02o_m2 at size 0.3, its bore's part against the strip's end beside it.)
  auto may = [&](int k, int step) { return way[k] == 0 || way[k] == step || turns[k] < 4; };
  for (std::size_t k = 0; k < n.size(); ++k) n[k] = p.curves[k].rule;
  auto sum = [&](const std::vector<int>& side) {
    int total = 0;
    for (int k : side) total += n[k];
    return total;
  };
  auto per = [&](int k, int count) { return p.curves[k].length / count; };
  auto off_size = [&](int k, int count) { return std::abs(std::log(per(k, count) / size)); };
  // Each round moves one curve of each unmet constraint; a chain of constraints settles in
  // about as many rounds as it is long.
  const int rounds = 64 + 4 * int(use.size());
  for (int round = 0; round < rounds; ++round) {
    bool met = true;
    for (int c : use) {
      const auto& [a, b] = p.constraints[c];
      const int sa = sum(a), sb = sum(b);
      if (sa == sb) continue;
      met = false;
      const auto& smaller = sa < sb ? a : b;
      const auto& larger = sa < sb ? b : a;
      int up = -1, down = -1;
      for (int k : smaller)
        if (may(k, +1) && n[k] + 2 <= 4 * p.curves[k].rule && (up < 0 || per(k, n[k]) > per(up, n[up]))) up = k;
      for (int k : larger)
        if (may(k, -1) && n[k] - 2 >= p.curves[k].fewest && per(k, n[k] - 2) <= 4 * size &&
            (down < 0 || per(k, n[k]) < per(down, n[down])))
          down = k;
      if (up < 0 && down < 0) return std::nullopt;
      const bool raise = up >= 0 && (down < 0 || off_size(up, n[up] + 2) <= off_size(down, n[down] - 2));
      const int k = raise ? up : down;
      if (way[k] != 0 && way[k] != (raise ? +1 : -1)) ++turns[k];
      way[k] = raise ? +1 : -1;
      n[k] += raise ? 2 : -2;
    }
    if (met) return n;
  }
  return std::nullopt;
}

// The constraints listed in `use` as an integer program (GLPK's branch and cut): every count
// even (twice an integer), at least its fewest; the sum over the curves of how far each count is
// from its own rule, as a share of the rule, least. A constraint that cannot be met takes a
// slack, each interval of it costing more than any count's distance from its rule, so that as
// many as can be met are. Counts for every curve (the others at their rule) and how many
// constraints took slack; nothing when GLPK finds no integer solution in its time (the best it
// found when its time runs out otherwise).
std::optional<std::pair<std::vector<int>, int>> solve(const Problem& p, const std::vector<int>& use) {
  std::vector<int> counts(p.curves.size());
  for (std::size_t k = 0; k < counts.size(); ++k) counts[k] = p.curves[k].rule;
  std::map<int, int> column;  // curve -> the column of half its count
  for (int c : use)
    for (const auto* side : {&p.constraints[c].first, &p.constraints[c].second})
      for (int k : *side) column.emplace(k, 0);
  std::unique_ptr<glp_prob, void (*)(glp_prob*)> lp(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MIN);
  const int curves = int(column.size());
  // Columns: per curve its half count (integer) then its distance from its rule; per constraint
  // two slacks.
  glp_add_cols(lp.get(), 2 * curves + 2 * int(use.size()));
  double most = 0;  // the largest distance a count could have, for the slack's price
  int j = 0;
  for (auto& [k, col] : column) {
    col = ++j;
    const auto& curve = p.curves[k];
    const int lo = std::max(1, (curve.fewest + 1) / 2), hi = std::max(lo, 8 * curve.rule / 2 + 4);
    glp_set_col_kind(lp.get(), col, GLP_IV);
    glp_set_col_bnds(lp.get(), col, GLP_DB, lo, hi);
    glp_set_col_bnds(lp.get(), curves + col, GLP_LO, 0, 0);
    glp_set_obj_coef(lp.get(), curves + col, 1.0);
    most += double(2 * hi) / curve.rule;
  }
  for (std::size_t c = 0; c < use.size(); ++c)
    for (int s = 0; s < 2; ++s) {
      const int col = 2 * curves + 2 * int(c) + s + 1;
      glp_set_col_bnds(lp.get(), col, GLP_LO, 0, 0);
      glp_set_obj_coef(lp.get(), col, 1 + most);
    }
  // Rows: a curve's distance at least its count's over and under its rule, as shares of it.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  int row = 0;
  auto entry = [&](int r, int col, double value) { ia.push_back(r), ja.push_back(col), ar.push_back(value); };
  glp_add_rows(lp.get(), 2 * curves + int(use.size()));
  for (const auto& [k, col] : column) {
    const double rule = p.curves[k].rule;
    glp_set_row_bnds(lp.get(), ++row, GLP_LO, -1, 0);  // d - 2m / rule >= -1
    entry(row, curves + col, 1), entry(row, col, -2 / rule);
    glp_set_row_bnds(lp.get(), ++row, GLP_LO, 1, 0);  // d + 2m / rule >= 1
    entry(row, curves + col, 1), entry(row, col, 2 / rule);
  }
  // Each constraint: its first side's counts less its second's, plus its slacks, nothing.
  for (std::size_t c = 0; c < use.size(); ++c) {
    std::map<int, double> coefficient;
    for (int k : p.constraints[use[c]].first) coefficient[column[k]] += 2;
    for (int k : p.constraints[use[c]].second) coefficient[column[k]] -= 2;
    glp_set_row_bnds(lp.get(), ++row, GLP_FX, 0, 0);
    for (const auto& [col, value] : coefficient)
      if (value != 0) entry(row, col, value);
    entry(row, 2 * curves + 2 * int(c) + 1, 1), entry(row, 2 * curves + 2 * int(c) + 2, -1);
  }
  glp_load_matrix(lp.get(), int(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  parm.tm_lim = 10000;  // ms
  // Out of time, the best integer solution found so far (if any: the status says) still holds.
  if (const int ret = glp_intopt(lp.get(), &parm); ret != 0 && ret != GLP_ETMLIM) return std::nullopt;
  if (const int status = glp_mip_status(lp.get()); status != GLP_OPT && status != GLP_FEAS) return std::nullopt;
  for (const auto& [k, col] : column) counts[k] = 2 * int(std::lround(glp_mip_col_val(lp.get(), col)));
  int unmet = 0;
  for (std::size_t c = 0; c < use.size(); ++c)
    unmet += glp_mip_col_val(lp.get(), 2 * curves + 2 * int(c) + 1) + glp_mip_col_val(lp.get(), 2 * curves + 2 * int(c) + 2) > 0.5;
  return std::make_pair(std::move(counts), unmet);
}

}  // namespace

int assign_intervals(Intervals& intervals, const std::vector<EqualIntervals>& constraints) {
  const Problem p = numbered(intervals, constraints);
  // Constraints meet only through the curves they share: each group of them, so joined, is met
  // on its own (a model's volumes far apart do not wait for each other).
  std::vector<int> root(p.curves.size());
  for (std::size_t k = 0; k < root.size(); ++k) root[k] = int(k);
  auto find = [&](int k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  for (const auto& [a, b] : p.constraints)
    for (const auto* side : {&a, &b})
      for (int k : *side) root[find(k)] = find(a[0]);
  std::map<int, std::vector<int>> groups;  // root curve -> its constraints
  for (std::size_t c = 0; c < p.constraints.size(); ++c) groups[find(p.constraints[c].first[0])].push_back(int(c));
  std::vector<int> counts(p.curves.size());
  for (std::size_t k = 0; k < counts.size(); ++k) counts[k] = p.curves[k].rule;
  int left_out = 0;
  for (const auto& [group_root, use] : groups) {
    auto met = meet(p, use, intervals.size());
    // Where the moves cannot meet them all (slabs 0.04 to 0.09 thick stacked at four levels on
    // three sides of a cut, each at least 2 layers: 5 left out, 9 surfaces cracked), the integer
    // program may.
    if (!met)
      if (auto solved = solve(p, use); solved && solved->second == 0) met = std::move(solved->first);
    if (!met) {
      // Some cannot be met together: keep each that can be with those kept before it.
      std::vector<int> kept;
      for (int c : use) {
        kept.push_back(c);
        if (auto trial = meet(p, kept, intervals.size()))
          met = std::move(trial);
        else
          kept.pop_back(), ++left_out;
      }
    }
    if (!met) continue;  // none could be kept: the own counts stand
    for (int c : use)
      for (const auto* side : {&p.constraints[c].first, &p.constraints[c].second})
        for (int k : *side) counts[k] = (*met)[k];
  }
  for (std::size_t k = 0; k < p.curves.size(); ++k) intervals.set(p.curves[k].edge, counts[k]);
  return left_out;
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
