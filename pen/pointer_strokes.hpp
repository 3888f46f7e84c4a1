#pragma once
// Pointer input into the strokes the pen session takes, live: the mouse and the tablet both
// come here as presses, moves and releases in window pixels (the mouse with pressure 1). A
// geometry stroke is ready as soon as it ends; gesture strokes (barrel button, or the right
// mouse button) wait kMultistrokeGapMs for a next stroke of the same gesture, as
// gestures/stroke_role.hpp groups recorded ones. What is being drawn stays visible as ink.
#include <optional>
#include <vector>

#include "gestures/stroke2d.hpp"
#include "gestures/stroke_role.hpp"

namespace hexpen::pen {

struct ReadyStrokes {
  gestures::MultiStroke strokes;
  bool barrel = false;
};

// Points carry the input's own time (the pen's clock, for speeds); release() and take() share
// one clock of the caller's, for the gap between the strokes of a gesture.
class PointerStrokes {
 public:
  void press(double x, double y, double pressure, double time_ms, bool barrel);
  void move(double x, double y, double pressure, double time_ms);  // ignored when not pressed
  void hold_barrel() { current_barrel_ = current_barrel_ || pressed_; }  // pressed mid-stroke: a gesture
  void release(double now_ms);
  bool pressed() const { return pressed_; }

  // The next gesture or stroke to handle at `now_ms`, if one is ready.
  std::optional<ReadyStrokes> take(double now_ms);

  // Everything to ink: the finished strokes not yet taken, then the one being drawn.
  std::vector<const gestures::Stroke2D*> ink() const;

 private:
  gestures::Stroke2D current_;
  bool pressed_ = false, current_barrel_ = false;
  gestures::MultiStroke waiting_;  // finished gesture strokes of one gesture
  double waiting_since_ms_ = 0;    // the last one's end
  std::optional<ReadyStrokes> geometry_;  // a finished geometry stroke
};

}  // namespace hexpen::pen
