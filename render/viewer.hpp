#pragma once
// The interactive viewer: a GLFW window with the model (or its mesh), the visual aids, live ink
// and the HUD. Mouse and tablet strokes go to a pen::PenSession, the same code that
// `hexpen session` runs headless, so a replayed capture does here what it does there.
//   mouse: left drag draws; right drag (or shift + left) draws a gesture; middle drag orbits,
//          shift + middle pans; the wheel zooms; Ctrl + click picks a vertex, curve or surface.
//   pen:   the tip draws; with the lower barrel button held it draws a gesture; with the upper
//          one it orbits, with both it pans; the eraser end dragged up or down zooms.
//   keys:  Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo, Enter cut, Esc cancel, I imprint and merge,
//          M mesh, S snapping, R regions, H mesh or model, O medial object, C ideal cutting
//          positions (the HUD's "cut here" runs one), F fit the view, Q quit.
#include <string>
#include <utility>
#include <vector>

#include "core/session.hpp"
#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"
#include "input/pen_source.hpp"
#include "pen/pen_session.hpp"

namespace hexpen::render {

struct ViewerOptions {
  int width = 1200, height = 900;
  std::string view = "iso";       // the starting view (pen/camera.hpp)
  bool visible = true;            // false: a hidden window, for tests and benchmarks
  bool hud = true;
  bool medial = false;            // start with the medial object shown
  bool cuts = false;              // start with the ideal cutting positions shown
  bool vsync = true;
  int max_frames = 0;             // stop after this many frames; 0: until closed
  double max_seconds = 0;         // stop after this long; 0: until closed
  bool exit_after_replay = false; // stop once the pen source has ended and its strokes are done
  std::string screenshot;         // write the last frame here (PNG)
};

struct ViewerReport {
  int frames = 0;
  double frame_ms_mean = 0, frame_ms_p95 = 0, frame_ms_max = 0;  // drawing and handling, per frame
  std::size_t triangles = 0;       // in the scene at the end
  std::size_t ink_samples = 0;     // pointer samples inked
  double ink_latency_ms_mean = 0, ink_latency_ms_max = 0;  // from a sample's arrival to its frame's swap
  int ink_frames_late = 0;         // samples first drawn later than the frame after their arrival
  std::vector<pen::StrokeOutcome> outcomes;
  std::vector<std::string> picks;  // what each Ctrl + click picked: "surface 3", "nothing"
  std::size_t cut_suggestions = 0; // ideal cutting positions shown at the end
  std::string source_end;          // how the pen source ended, if it did
};

// Runs the window until it is closed or a limit of `options` is reached. `pen` may be null
// (mouse only); `tablet_area_mm` is the area mapped onto the window (zeros: the pen's extent
// is unknown and a 216 x 135 mm medium tablet is assumed). Throws RenderError without a display.
ViewerReport run_viewer(core::Session& session, gestures::Recogniser recogniser, gestures::GestureBindings bindings,
                        input::PenSource* pen, std::pair<double, double> tablet_area_mm, const ViewerOptions& options);

}  // namespace hexpen::render
