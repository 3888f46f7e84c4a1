#pragma once
// Reads a PenSource to its end, turning its samples into strokes: what the pen session does
// with a live tablet or a replayed capture. When the source ends or fails in the middle of a
// stroke (the tablet unplugged, a read error) that stroke is finished cleanly, the error is
// kept, and the caller carries on.
#include <functional>
#include <string>
#include <vector>

#include "input/pen_source.hpp"
#include "input/stroke.hpp"

namespace hexpen::input {

struct StrokeStreamEnd {
  std::size_t samples = 0, strokes = 0;
  bool cut_mid_stroke = false;  // the source ended while the pen was down
  std::string error;            // empty when the source simply ended
};

// Calls `on_stroke` for each finished stroke. `max_timeouts`: stop after this many reads in a
// row brought nothing (-1: never).
StrokeStreamEnd read_strokes(PenSource& source, const std::function<void(Stroke&&)>& on_stroke, int timeout_ms = 100,
                             int max_timeouts = -1);

}  // namespace hexpen::input
