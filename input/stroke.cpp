#include "input/stroke.hpp"

namespace hexpen::input {

std::optional<Stroke> StrokeBuilder::feed(const PenSample& s) {
  const bool down = s.in_proximity && s.contact;
  if (active_ && (!down || s.tool != current_.tool)) {
    auto done = finish();
    if (down) {  // a tool change in contact starts the next stroke at once
      active_ = true;
      current_ = {{s}, s.tool, s.buttons & ~kTip};
    }
    return done;
  }
  if (!down) return std::nullopt;
  if (!active_) {
    active_ = true;
    current_ = {{}, s.tool, 0};
  }
  current_.samples.push_back(s);
  current_.buttons_held |= s.buttons & ~kTip;
  return std::nullopt;
}

std::optional<Stroke> StrokeBuilder::finish() {
  if (!active_) return std::nullopt;
  active_ = false;
  return std::move(current_);
}

}  // namespace hexpen::input
