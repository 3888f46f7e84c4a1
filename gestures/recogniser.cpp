#include "gestures/recogniser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "gestures/resample.hpp"

namespace hexpen::gestures {
namespace {

constexpr int kPoints = 32;
constexpr double kTurningWeight = 0.3;
// Score lost per half turn of difference in total turning: it tells a curly brace (a cusp and
// two bends, about three half turns) from a square bracket (two right angles, one), which the
// aligned points and tangents confuse when the middle nub sits elsewhere along the stroke.
// Measured on the $1 set (user-independent, K = 10): 97.4% without it, 97.9-98.4% with it.
constexpr double kTotalTurningPenalty = 0.05;
// The best kRerank templates by that rank are ranked again, less kWarpWeight times their
// warped_distance(). Measured on the $1 set (user-independent, K = 10, seeds 1-6, rotation 0):
// 98.2% without the second ranking, 98.9% with it (band 5 and point weight 0.25 the best of
// those tried: bands 2-8, point weights 0-2, weights 0.5-10).
constexpr int kRerank = 10;
constexpr double kWarpWeight = 1.5;
constexpr int kWarpBand = 5;
constexpr double kWarpPointWeight = 0.25;
// Tall and wide versions of one shape (a triangle, a circle) are half brought to one aspect
// before matching: a square root of the stretch that would make the box square, only for
// shapes whose narrow side is over kFlatAspect of their wide one (lines and other flat shapes
// keep their aspect, which is what they are). $1 on the same set: 98.9% -> 99.0%.
constexpr double kFlatAspect = 0.3;

struct DotCross {
  double dot = 0, cross = 0;
};

// The sums whose combination cos(r) dot + sin(r) cross is the correlation after rotating b by r.
DotCross dot_cross(const double* a, const double* b, std::size_t n) {
  DotCross d;
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    d.dot += a[i] * b[i] + a[i + 1] * b[i + 1];
    d.cross += a[i] * b[i + 1] - a[i + 1] * b[i];
  }
  return d;
}

}  // namespace

// Protractor's best rotation of the drawing onto the template, clamped to the template's
// tolerance, applied to both the shape (points) and its turning (unit tangents): the tangents
// tell a rounded corner from a sharp one, which the points alone blur.
Recogniser::Match Recogniser::similarity(const Template& t, const std::vector<double>& v) {
  const std::size_t np = 2 * kPoints;
  const DotCross p = dot_cross(t.vector.data(), v.data(), np);
  const DotCross q = dot_cross(t.vector.data() + np, v.data() + np, v.size() - np);
  // Within the tolerance the best rotation's cosine and sine follow from the sums themselves.
  Match m;
  m.cos = t.cos_tolerance, m.sin = p.cross >= 0 ? t.sin_tolerance : -t.sin_tolerance;
  const double r = std::sqrt(p.dot * p.dot + p.cross * p.cross);
  if (r > 0 && p.dot / r >= t.cos_tolerance) m.cos = p.dot / r, m.sin = p.cross / r;
  const double shape = p.dot * m.cos + p.cross * m.sin;
  const double turning = (q.dot * m.cos + q.cross * m.sin) / (kPoints - 1);
  m.score = std::clamp((1 - kTurningWeight) * shape + kTurningWeight * turning, -1.0, 1.0);
  return m;
}

// Dynamic time warping of the drawing (turned by the match's rotation) onto the template, within
// kWarpBand steps of the diagonal: the mean, along the best alignment, of one less the cosine
// between tangents plus kWarpPointWeight times the squared distance between points (times
// kPoints: in units of the shape's mean squared radius). Where the fixed alignment of similarity() compares a corner drawn at
// 40 % of the stroke with one at 50 %, warping lines the corners up and compares their shapes.
double Recogniser::warped_distance(const Template& t, const std::vector<double>& v, const Match& m) {
  constexpr int n = kPoints - 1;  // tangents
  const std::size_t np = 2 * kPoints;
  std::array<double, 2 * kPoints> points;
  std::array<double, 2 * n> tangents;
  for (int i = 0; i < kPoints; ++i) {  // the drawing turned by -rotation, as similarity() scores it
    points[2 * i] = v[2 * i] * m.cos + v[2 * i + 1] * m.sin;
    points[2 * i + 1] = -v[2 * i] * m.sin + v[2 * i + 1] * m.cos;
  }
  for (int i = 0; i < n; ++i) {
    tangents[2 * i] = v[np + 2 * i] * m.cos + v[np + 2 * i + 1] * m.sin;
    tangents[2 * i + 1] = -v[np + 2 * i] * m.sin + v[np + 2 * i + 1] * m.cos;
  }
  const double* tp = t.vector.data();
  const double* tt = t.vector.data() + np;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, (n + 1) * (n + 1)> cost;
  cost.fill(inf);
  auto at = [&](int i, int j) -> double& { return cost[i * (n + 1) + j]; };
  at(0, 0) = 0;
  for (int i = 1; i <= n; ++i)
    for (int j = std::max(1, i - kWarpBand); j <= std::min(n, i + kWarpBand); ++j) {
      // Tangent i-1 ends at point i: compare both, template's i against the drawing's j.
      const double* a = tt + 2 * (i - 1);
      const double* b = tangents.data() + 2 * (j - 1);
      const double dx = tp[2 * i] - points[2 * j], dy = tp[2 * i + 1] - points[2 * j + 1];
      const double local = 1 - (a[0] * b[0] + a[1] * b[1]) + kWarpPointWeight * kPoints * (dx * dx + dy * dy);
      at(i, j) = local + std::min({at(i - 1, j), at(i, j - 1), at(i - 1, j - 1)});
    }
  return at(n, n) / n;
}

namespace {

// The same gesture drawn the other way round: points in reverse order, tangents reversed too.
std::vector<double> reversed(const std::vector<double>& v) {
  std::vector<double> r(v.size());
  const std::size_t np = 2 * kPoints;
  for (std::size_t i = 0; i < np; i += 2) {
    r[np - 2 - i] = v[i];
    r[np - 1 - i] = v[i + 1];
  }
  const std::size_t nt = v.size() - np;
  for (std::size_t i = 0; i < nt; i += 2) {
    r[np + nt - 2 - i] = -v[np + i];
    r[np + nt - 1 - i] = -v[np + i + 1];
  }
  return r;
}

// The sum of the absolute angles between consecutive tangents of a gesture vector, in radians.
double total_turning(const std::vector<double>& v) {
  double turning = 0;
  for (std::size_t i = 2 * kPoints; i + 3 < v.size(); i += 2)
    turning += std::abs(std::atan2(v[i] * v[i + 3] - v[i + 1] * v[i + 2], v[i] * v[i + 2] + v[i + 1] * v[i + 3]));
  return turning;
}

}  // namespace

std::vector<double> gesture_vector(const MultiStroke& strokes) {
  Stroke2D joined;
  for (const auto& s : strokes)
    for (const auto& p : s) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};  // a broken stroke is no gesture
      joined.push_back(p);
    }
  if (joined.empty()) return {};
  // Centre and scale down before resampling, so that huge coordinates cannot overflow.
  double cx = 0, cy = 0, extent = 0;
  for (const auto& p : joined) cx += p.x / joined.size(), cy += p.y / joined.size();
  for (const auto& p : joined) extent = std::max({extent, std::abs(p.x - cx), std::abs(p.y - cy)});
  if (extent > 0)
    for (auto& p : joined) p.x = (p.x - cx) / extent, p.y = (p.y - cy) / extent;
  double x0 = joined[0].x, x1 = x0, y0 = joined[0].y, y1 = y0;
  for (const auto& p : joined) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double w = x1 - x0, h = y1 - y0;
  if (std::min(w, h) > kFlatAspect * std::max(w, h)) {
    const double sx = std::sqrt(std::max(w, h) / w), sy = std::sqrt(std::max(w, h) / h);
    for (auto& p : joined) p.x *= sx, p.y *= sy;
  }
  const Stroke2D pts = resample(joined, kPoints);
  cx = cy = 0;
  for (const auto& p : pts) cx += p.x / pts.size(), cy += p.y / pts.size();
  std::vector<double> v;
  double norm = 0;
  for (const auto& p : pts) {
    v.push_back(p.x - cx);
    v.push_back(p.y - cy);
    norm += (p.x - cx) * (p.x - cx) + (p.y - cy) * (p.y - cy);
  }
  norm = std::sqrt(norm);
  if (norm > 0)
    for (auto& c : v) c /= norm;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double dx = pts[i + 1].x - pts[i].x, dy = pts[i + 1].y - pts[i].y, len = std::hypot(dx, dy);
    v.push_back(len > 0 ? dx / len : 0);
    v.push_back(len > 0 ? dy / len : 0);
  }
  return v;
}

void Recogniser::add(const std::string& name, const MultiStroke& example, double tolerance_deg) {
  auto v = gesture_vector(example);
  if (v.empty()) return;
  const double tolerance = std::clamp(tolerance_deg, 0.0, 180.0) * std::numbers::pi / 180;
  templates_.push_back({name, v, total_turning(v), std::cos(tolerance), std::sin(tolerance)});
}

Recognition Recogniser::recognise(const MultiStroke& strokes) const {
  Recognition r;
  r.score = -1;
  const auto v = gesture_vector(strokes);
  if (v.empty()) return r;
  const auto back = reversed(v);  // drawn the other way round
  const double turning = total_turning(v);
  // The turning penalty and the warped distance rank the templates; the recognised class's best
  // similarity alone decides acceptance, so that the rejection rule stays what the score says.
  struct Candidate {
    double rank;
    Match match;
    const Template* t;
    const std::vector<double>* drawing;  // v or back
  };
  std::vector<Candidate> candidates;
  candidates.reserve(templates_.size());
  for (const auto& t : templates_) {
    const Match forward = similarity(t, v), backward = similarity(t, back);
    const bool reverse = backward.score > forward.score;
    const Match& m = reverse ? backward : forward;
    const double rank = m.score - kTotalTurningPenalty * std::abs(t.turning - turning) / std::numbers::pi;
    candidates.push_back({rank, m, &t, reverse ? &back : &v});
  }
  const auto top = candidates.begin() + std::min<std::ptrdiff_t>(kRerank, candidates.size());
  std::partial_sort(candidates.begin(), top, candidates.end(), [](const auto& a, const auto& b) { return a.rank > b.rank; });
  double best_rank = -std::numeric_limits<double>::infinity();
  for (auto c = candidates.begin(); c != top; ++c) {
    const double rank = c->rank - kWarpWeight * warped_distance(*c->t, *c->drawing, c->match);
    if (rank > best_rank) best_rank = rank, r.best = c->t->name;
  }
  // Acceptance goes by the class's closest template, warped or not.
  for (auto c = candidates.begin(); c != top; ++c)
    if (c->t->name == r.best) r.score = std::max(r.score, c->match.score);
  if (r.score >= accept_score_) r.name = r.best;
  return r;
}

}  // namespace hexpen::gestures
