#include "core/level_pieces.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>

#include <algorithm>
#include <cmath>

namespace hexpen::core {

namespace {

gp_XYZ point(const TopoDS_Vertex& v) { return BRep_Tool::Pnt(v).XYZ(); }

// A point moved along the sweep onto the plane square to it through the origin: the same for
// every level.
gp_XYZ flattened(const gp_XYZ& p, const gp_XYZ& d) { return p - d * p.Dot(d); }

// Whether `part` lies along `piece` moved along `along`, end to end (either way round).
bool along_piece(const TopoDS_Edge& part, const TopoDS_Edge& piece, const gp_Dir& along, double tolerance) {
  const gp_XYZ d = along.XYZ();
  const gp_XYZ a = flattened(point(TopExp::FirstVertex(part)), d), b = flattened(point(TopExp::LastVertex(part)), d);
  const gp_XYZ c = flattened(point(TopExp::FirstVertex(piece)), d), e = flattened(point(TopExp::LastVertex(piece)), d);
  if (BRepAdaptor_Curve(part).GetType() != GeomAbs_Line) return false;
  return ((a - c).Modulus() <= tolerance && (b - e).Modulus() <= tolerance) || ((a - e).Modulus() <= tolerance && (b - c).Modulus() <= tolerance);
}

}  // namespace

std::optional<PieceSpans> level_pieces(const std::vector<std::pair<double, std::vector<TopoDS_Edge>>>& levels,
                                       const std::vector<gp_Pnt>& vertices, const gp_Dir& along, double tolerance,
                                       std::vector<TopoDS_Edge>& pieces) {
  if (levels.size() < 2) return std::nullopt;
  const gp_XYZ d = along.XYZ();
  gp_XYZ u(0, 0, 0), foot(0, 0, 0);  // the face's line, flattened: its direction and a point
  for (const auto& [level, edges] : levels)
    for (const auto& e : edges) {
      if (BRepAdaptor_Curve(e).GetType() != GeomAbs_Line) return std::nullopt;
      const gp_XYZ a = flattened(point(TopExp::FirstVertex(e)), d), b = flattened(point(TopExp::LastVertex(e)), d);
      gp_XYZ w = b - a;
      if (w.Modulus() <= tolerance) return std::nullopt;
      w.Normalize();
      if (u.Modulus() == 0) u = w, foot = a;
      else if (std::abs(std::abs(w.Dot(u)) - 1) > 1e-9 || (a - foot - u * (a - foot).Dot(u)).Modulus() > tolerance) return std::nullopt;
    }
  auto t_of = [&](const gp_XYZ& p) { return (flattened(p, d) - foot).Dot(u); };
  // Each level one run along the line, all over the same stretch; how many vertices it has.
  double t0 = 0, t1 = 0;
  std::vector<std::size_t> vertex_count(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    std::vector<std::pair<double, double>> spans;
    for (const auto& e : levels[k].second) {
      const double a = t_of(point(TopExp::FirstVertex(e))), b = t_of(point(TopExp::LastVertex(e)));
      spans.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(spans.begin(), spans.end());
    for (std::size_t i = 1; i < spans.size(); ++i)
      if (std::abs(spans[i].first - spans[i - 1].second) > tolerance) return std::nullopt;  // not one run
    if (k == 0) t0 = spans.front().first, t1 = spans.back().second;
    else if (std::abs(spans.front().first - t0) > tolerance || std::abs(spans.back().second - t1) > tolerance) return std::nullopt;
    vertex_count[k] = spans.size() + 1;
  }
  // The breaks: the vertices on the line, within its stretch.
  std::vector<double> breaks{t0, t1};
  for (const auto& v : vertices) {
    const gp_XYZ q = flattened(v.XYZ(), d) - foot;
    if ((q - u * q.Dot(u)).Modulus() > tolerance) continue;  // off the line
    const double t = q.Dot(u);
    if (t > t0 + tolerance && t < t1 - tolerance) breaks.push_back(t);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [&](double a, double b) { return b - a <= tolerance; }), breaks.end());
  // (A level's vertices are among the breaks: as many means the same.)
  if (std::all_of(vertex_count.begin(), vertex_count.end(), [&](std::size_t n) { return n == breaks.size(); })) return std::nullopt;
  // The pieces, at the first level: along its line from one of its points.
  const gp_XYZ base = point(TopExp::FirstVertex(levels[0].second[0]));
  auto at = [&](double t) { return gp_Pnt(base + u * (t - t_of(base))); };
  std::vector<TopoDS_Edge> between;  // breaks i to i + 1
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    BRepBuilderAPI_MakeEdge make(at(breaks[i]), at(breaks[i + 1]));
    if (!make.IsDone()) return std::nullopt;
    const auto known = std::find_if(pieces.begin(), pieces.end(), [&](const TopoDS_Edge& p) { return along_piece(make.Edge(), p, along, tolerance); });
    between.push_back(known != pieces.end() ? *known : pieces.emplace_back(make.Edge()));
  }
  PieceSpans out;
  for (const auto& [level, edges] : levels)
    for (const auto& e : edges) {
      const double a = t_of(point(TopExp::FirstVertex(e))), b = t_of(point(TopExp::LastVertex(e)));
      std::vector<TopoDS_Edge> spanned;
      for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
        if (breaks[i] >= std::min(a, b) - tolerance && breaks[i + 1] <= std::max(a, b) + tolerance) spanned.push_back(between[i]);
      out.emplace_back(e, std::move(spanned));
    }
  return out;
}

std::vector<gp_Pnt> nodes_along_pieces(const TopoDS_Edge& edge, const std::vector<TopoDS_Edge>& pieces, const std::vector<int>& counts,
                                       double tolerance) {
  const gp_XYZ a = point(TopExp::FirstVertex(edge)), b = point(TopExp::LastVertex(edge));
  const double length = (b - a).Modulus();
  if (!(length > tolerance) || pieces.size() != counts.size()) return {};
  const gp_XYZ u = (b - a) / length;
  std::vector<std::pair<std::pair<double, double>, int>> stretches;  // (from, to) along the edge, count
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double s = (point(TopExp::FirstVertex(pieces[i])) - a).Dot(u), t = (point(TopExp::LastVertex(pieces[i])) - a).Dot(u);
    stretches.push_back({{std::min(s, t), std::max(s, t)}, counts[i]});
  }
  std::sort(stretches.begin(), stretches.end());
  std::vector<gp_Pnt> nodes{gp_Pnt(a)};
  double reached = 0;
  for (const auto& [span, count] : stretches) {
    if (std::abs(span.first - reached) > tolerance || count < 1) return {};
    for (int k = 1; k <= count; ++k) nodes.emplace_back(a + u * (span.first + (span.second - span.first) * k / count));
    reached = span.second;
  }
  if (std::abs(reached - length) > tolerance) return {};
  nodes.back() = gp_Pnt(b);
  return nodes;
}

}  // namespace hexpen::core
