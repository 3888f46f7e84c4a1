#include "gestures/stroke_role.hpp"

#include <cstdio>

namespace hexpen::gestures {
namespace {

std::string scored(const Recognition& r) {
  char score[32];
  std::snprintf(score, sizeof score, "%.3f", r.score);
  return (r.best.empty() ? std::string("nothing") : r.best) + " " + score;
}

}  // namespace

std::vector<std::vector<std::size_t>> group_gesture_strokes(const std::vector<DrawnStroke>& strokes, double max_gap_ms) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const auto& s = strokes[i];
    bool joins = false;
    if (i > 0 && !groups.empty() && s.barrel && strokes[i - 1].barrel && !s.points.empty() &&
        !strokes[i - 1].points.empty())
      joins = s.points.front().t_ms - strokes[i - 1].points.back().t_ms <= max_gap_ms;
    if (joins)
      groups.back().push_back(i);
    else
      groups.push_back({i});
  }
  return groups;
}

StrokeRole decide_stroke_role(const Recognition& r, bool barrel_held, const GestureBindings& bindings,
                              double unprompted_score) {
  using Kind = StrokeRole::Kind;
  const GestureBinding* binding = r.name.empty() ? nullptr : bindings.find(r.name);
  if (barrel_held) {
    if (r.name.empty()) return {Kind::Ignored, {}, "no gesture (best " + scored(r) + ")"};
    if (!binding) return {Kind::Ignored, {}, "gesture " + scored(r) + " has no binding"};
    return {Kind::Command, binding->action, "gesture " + scored(r) + " -> " + std::string(action_name(binding->action))};
  }
  if (binding && binding->without_button && r.score >= unprompted_score)
    return {Kind::Command, binding->action, "gesture " + scored(r) + " -> " + std::string(action_name(binding->action))};
  return {Kind::Geometry, {}, "geometry (best gesture " + scored(r) + ")"};
}

}  // namespace hexpen::gestures
