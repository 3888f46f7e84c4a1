#pragma once
// Where the app turns the input layer's strokes into the gestures layer's, and finds the
// gesture templates and bindings: shared by `hexpen gestures` and `hexpen session`.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"
#include "gestures/stroke_role.hpp"
#include "input/stroke.hpp"

#include "pen/pen_session.hpp"

namespace hexpen::app {

// Tablet mm and microseconds to points with times in ms and pressure; the lower barrel button
// to `barrel`. (Inline: the cross-layer tests use it too.)
inline gestures::DrawnStroke drawn_stroke(const input::Stroke& s) {
  gestures::DrawnStroke d;
  d.barrel = (s.buttons_held & input::kBarrel1) != 0;
  d.points.reserve(s.samples.size());
  for (const auto& p : s.samples) d.points.push_back({p.x_mm, p.y_mm, p.time_us / 1000.0, p.pressure});
  return d;
}

struct CaptureStrokes {
  std::size_t device_index = 0;                // the capture's device they come from
  std::vector<gestures::DrawnStroke> strokes;  // in tablet mm
  double width_mm = 0, height_mm = 0;          // the tablet's area (from the device, else the strokes' extent)
};

// The pen strokes of a capture's first device that has any. Throws UserError when none has.
CaptureStrokes drawn_strokes(const std::string& capture);

// The built-in templates and bindings (data/gestures/), the user's own templates
// ($XDG_CONFIG_HOME/hexpen/gestures.tsv, else ~/.config/hexpen/gestures.tsv) and bindings
// (bindings.conf there, replacing the built-in ones), or the files given instead.
struct GestureFiles {
  std::string user_templates;  // empty: the default
  std::string bindings_file;   // empty: the user's, else the built-in ones
  std::string templates_path() const;
  std::string bindings_path() const;
  gestures::GestureBindings bindings() const;
  gestures::Recogniser recogniser(const gestures::GestureBindings& bindings) const;
};

// A capture's gestures run through a pen session, the tablet's area mapped onto the session's
// viewport keeping proportions (as a tablet driver does): what `hexpen session` and the demo
// do. `after_each`, when given, is called after each gesture or stroke.
struct ReplayedGesture {
  pen::CapturedGesture gesture;
  pen::StrokeOutcome outcome;
};
std::vector<ReplayedGesture> replay_capture(pen::PenSession& pen, const CaptureStrokes& capture,
                                            const std::function<void(const ReplayedGesture&)>& after_each = {});

// One stroke's outcome as `hexpen session --json` and `hexpen view --json` print it.
nlohmann::json outcome_json(const pen::StrokeOutcome& o);

}  // namespace hexpen::app
