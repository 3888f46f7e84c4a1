#pragma once
// Interval assignment over the merged model: how many mesh segments each curve gets, so that every
// face and volume meeting a curve splits it the same way, and each scheme's counts add up (the
// sides of a sweep all as many as its layers, a linking face as many segments along its target
// edge as along its source edge). A curve nobody constrains keeps its own rule (edge_intervals,
// core/quad_mesher.hpp: its length over the size, even, and enough for its turning).
#include <TopoDS_Edge.hxx>
#include <TopoDS_TShape.hxx>
#include <gp_Pnt.hxx>

#include <unordered_map>
#include <vector>

namespace hexpen::core {

class Intervals {
 public:
  // Every curve by its own rule at target edge length `size`: what a face meshed alone needs.
  Intervals(double size) : size_(size) {}  // implicit on purpose: a size is an assignment of nothing
  double size() const { return size_; }
  // The curve's count: as assigned, else its own rule.
  int of(const TopoDS_Edge& edge) const;
  int of(const std::vector<TopoDS_Edge>& edges) const;  // summed
  void set(const TopoDS_Edge& edge, int intervals);
  // Where the curve's nodes lie, its count + 1 of them from its first vertex (TopExp::FirstVertex)
  // to its last, when they are not evenly spaced (a sweep carries a neighbour's nodes onto it,
  // see place_carried_nodes in core/sweep_mesher.cpp); null when they are. Sweeps' layers follow
  // them along their sides, grids of faces (structured, submapped, ring, circle) on their
  // edges (edge_nodes, core/quad_mesher.hpp), and a paved face's nodes are moved onto them.
  const std::vector<gp_Pnt>* nodes(const TopoDS_Edge& edge) const;
  void place(const TopoDS_Edge& edge, std::vector<gp_Pnt> nodes);

 private:
  double size_;
  std::unordered_map<const TopoDS_TShape*, int> assigned_;
  std::unordered_map<const TopoDS_TShape*, std::vector<gp_Pnt>> placed_;
};

// The curves of `a` together get as many segments as those of `b` (both sides non-empty: a
// constraint with an empty side is ignored).
struct EqualIntervals {
  std::vector<TopoDS_Edge> a, b;
};

// Starts every curve in the constraints at its own rule and, while one is unmet, moves a curve
// of it by two segments (counts stay even, as paved faces need), up on its smaller side or down
// on its larger, whichever stays nearer the size. Constraints that cannot be met with the
// others are left out; returns how many, 0 when all hold.
int assign_intervals(Intervals& intervals, const std::vector<EqualIntervals>& constraints);

// A curve split into `parts` (a source face cut along a target's outline): `total` segments
// shared out by length, each part even and at least 2; nothing when there are too few to share.
void spread_intervals(Intervals& intervals, const std::vector<TopoDS_Edge>& parts, int total);

}  // namespace hexpen::core
