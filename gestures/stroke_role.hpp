#pragma once
// Is a stroke a gesture or geometry? The rule, documented for users in
// data/gestures/bindings.conf:
//  - barrel button held: the stroke is a gesture. Recognised and bound, it runs its action;
//    otherwise it does nothing (the user meant a command; guessing one would cost more).
//  - no button: the stroke is geometry (a cut to beautify and snap), unless it is recognised as
//    a gesture bound `always` with a score of at least `unprompted_score`.
#include <string>
#include <vector>

#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"

namespace hexpen::gestures {

struct StrokeRole {
  enum class Kind { Geometry, Command, Ignored };
  Kind kind = Kind::Geometry;
  GestureAction action = GestureAction::Accept;  // when kind is Command
  std::string reason;                            // one line for the HUD and the log
};

inline constexpr double kUnpromptedGestureScore = 0.95;

// A stroke as drawn: its points and whether the barrel button was held.
struct DrawnStroke {
  Stroke2D points;
  bool barrel = false;
};

// Consecutive barrel-button strokes, each starting within `max_gap_ms` of the previous one's
// end, form one gesture (an x of two lines); every other stroke stands alone. Returns the
// strokes' indices, group by group, in drawing order.
inline constexpr double kMultistrokeGapMs = 600;
std::vector<std::vector<std::size_t>> group_gesture_strokes(const std::vector<DrawnStroke>& strokes,
                                                            double max_gap_ms = kMultistrokeGapMs);

StrokeRole decide_stroke_role(const Recognition& recognition, bool barrel_held, const GestureBindings& bindings,
                              double unprompted_score = kUnpromptedGestureScore);

}  // namespace hexpen::gestures
