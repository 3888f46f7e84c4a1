#pragma once
// Strokes: the samples from a contact-down to the contact-up, hover kept apart.
#include <optional>
#include <vector>

#include "input/pen_sample.hpp"

namespace hexpen::input {

struct Stroke {
  std::vector<PenSample> samples;  // all in contact
  Tool tool = Tool::Pen;
  std::uint32_t buttons_held = 0;  // barrel buttons held at any time during the stroke
};

class StrokeBuilder {
 public:
  // Returns a finished stroke when this sample ends one (contact up, proximity out, tool change).
  std::optional<Stroke> feed(const PenSample& sample);
  // Ends the stroke in progress, if any: the source ended or the device went away mid-stroke.
  std::optional<Stroke> finish();
  bool in_stroke() const { return active_; }

 private:
  Stroke current_;
  bool active_ = false;
};

}  // namespace hexpen::input
