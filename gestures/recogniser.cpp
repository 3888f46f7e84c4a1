#include "gestures/recogniser.hpp"

#include <algorithm>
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
double Recogniser::similarity(const Template& t, const std::vector<double>& v) {
  const std::size_t np = 2 * kPoints;
  const DotCross p = dot_cross(t.vector.data(), v.data(), np);
  const DotCross q = dot_cross(t.vector.data() + np, v.data() + np, v.size() - np);
  // Within the tolerance the best rotation's cosine and sine follow from the sums themselves.
  double c = t.cos_tolerance, s = p.cross >= 0 ? t.sin_tolerance : -t.sin_tolerance;
  const double r = std::sqrt(p.dot * p.dot + p.cross * p.cross);
  if (r > 0 && p.dot / r >= t.cos_tolerance) c = p.dot / r, s = p.cross / r;
  const double shape = p.dot * c + p.cross * s;
  const double turning = (q.dot * c + q.cross * s) / (kPoints - 1);
  return std::clamp((1 - kTurningWeight) * shape + kTurningWeight * turning, -1.0, 1.0);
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
  // The turning penalty ranks the templates; the best one's similarity alone decides acceptance,
  // so that the rejection rule stays what the acceptance score says.
  double best_rank = -std::numeric_limits<double>::infinity();
  for (const auto& t : templates_) {
    const double s = std::max(similarity(t, v), similarity(t, back));
    const double rank = s - kTotalTurningPenalty * std::abs(t.turning - turning) / std::numbers::pi;
    if (rank > best_rank) best_rank = rank, r.score = s, r.best = t.name;
  }
  if (r.score >= accept_score_) r.name = r.best;
  return r;
}

}  // namespace hexpen::gestures
