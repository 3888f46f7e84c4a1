#include "pen/pointer_strokes.hpp"

#include <cmath>

namespace hexpen::pen {

void PointerStrokes::press(double x, double y, double pressure, double time_ms, bool barrel) {
  if (pressed_) release(time_ms);
  pressed_ = true;
  current_barrel_ = barrel;
  current_.clear();
  move(x, y, pressure, time_ms);
}

void PointerStrokes::move(double x, double y, double pressure, double time_ms) {
  if (!pressed_ || !std::isfinite(x) || !std::isfinite(y)) return;
  current_.push_back({x, y, time_ms, std::isfinite(pressure) ? pressure : 1.0});
}

void PointerStrokes::release(double now_ms) {
  if (!pressed_) return;
  pressed_ = false;
  if (current_.empty()) return;
  if (current_barrel_) {
    waiting_.push_back(std::move(current_));
    waiting_since_ms_ = now_ms;
  } else {
    geometry_ = ReadyStrokes{{std::move(current_)}, false};
  }
  current_.clear();
}

std::optional<ReadyStrokes> PointerStrokes::take(double now_ms) {
  // Strokes are taken in the order drawn: a waiting gesture goes before a later geometry stroke.
  const bool gesture_done = !waiting_.empty() && !(pressed_ && current_barrel_) &&
                            (geometry_ || now_ms - waiting_since_ms_ > gestures::kMultistrokeGapMs);
  if (gesture_done) {
    ReadyStrokes ready{std::move(waiting_), true};
    waiting_.clear();
    return ready;
  }
  if (geometry_ && waiting_.empty()) {
    auto ready = std::move(geometry_);
    geometry_.reset();
    return ready;
  }
  return std::nullopt;
}

std::vector<const gestures::Stroke2D*> PointerStrokes::ink() const {
  std::vector<const gestures::Stroke2D*> out;
  for (const auto& s : waiting_) out.push_back(&s);
  if (geometry_) out.push_back(&geometry_->strokes.front());
  if (pressed_) out.push_back(&current_);
  return out;
}

}  // namespace hexpen::pen
