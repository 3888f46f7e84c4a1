#include "gestures/recogniser.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gestures/resample.hpp"

namespace hexpen::gestures {
namespace {

constexpr int kPoints = 32;

// Protractor: the similarity of a and b after rotating b by the best angle within +-limit.
double similarity(const std::vector<double>& a, const std::vector<double>& b, double limit) {
  double dot = 0, cross = 0;
  for (std::size_t i = 0; i + 1 < a.size(); i += 2) {
    dot += a[i] * b[i] + a[i + 1] * b[i + 1];
    cross += a[i] * b[i + 1] - a[i + 1] * b[i];
  }
  double angle = std::clamp(std::atan2(cross, dot), -limit, limit);
  return std::clamp(dot * std::cos(angle) + cross * std::sin(angle), -1.0, 1.0);
}

std::vector<double> reversed(const std::vector<double>& v) {
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
    r[v.size() - 2 - i] = v[i];
    r[v.size() - 1 - i] = v[i + 1];
  }
  return r;
}

}  // namespace

std::vector<double> gesture_vector(const MultiStroke& strokes) {
  Stroke2D joined;
  for (const auto& s : strokes) joined.insert(joined.end(), s.begin(), s.end());
  std::vector<double> v;
  if (joined.empty()) return v;
  const Stroke2D pts = resample(joined, kPoints);
  double cx = 0, cy = 0;
  for (const auto& p : pts) cx += p.x, cy += p.y;
  cx /= pts.size(), cy /= pts.size();
  double norm = 0;
  for (const auto& p : pts) {
    v.push_back(p.x - cx);
    v.push_back(p.y - cy);
    norm += (p.x - cx) * (p.x - cx) + (p.y - cy) * (p.y - cy);
  }
  norm = std::sqrt(norm);
  if (norm > 0)
    for (auto& c : v) c /= norm;
  return v;
}

void Recogniser::add(const std::string& name, const MultiStroke& example, double tolerance_deg) {
  auto v = gesture_vector(example);
  if (v.empty()) return;
  templates_.push_back({name, v, std::clamp(tolerance_deg, 0.0, 180.0) * std::numbers::pi / 180});
}

Recognition Recogniser::recognise(const MultiStroke& strokes) const {
  Recognition r;
  r.score = -1;
  const auto v = gesture_vector(strokes);
  if (v.empty()) return r;
  const auto back = reversed(v);  // drawn the other way round
  for (const auto& t : templates_) {
    double s = std::max(similarity(t.vector, v, t.tolerance_rad), similarity(t.vector, back, t.tolerance_rad));
    if (s > r.score) r.score = s, r.best = t.name;
  }
  if (r.score >= accept_score_) r.name = r.best;
  return r;
}

}  // namespace hexpen::gestures
