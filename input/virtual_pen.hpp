#pragma once
// The project's virtual pen: draws paths given in tablet millimetres as the evdev event stream
// an Intuos Pro M sends at 200 Hz (hover in, pressure ramps at touch-down and lift-off, barrel
// button, tilt), so tests and demos exercise the same decoders as a real tablet. Written out
// with EvemuWriter, its streams are the project's own captures.
#include <vector>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

struct VirtualPenStroke {
  struct Point {
    double x_mm = 0, y_mm = 0;
  };
  std::vector<Point> path;
  bool barrel = false;   // the lower barrel button is held from before touch-down to after lift
  double pressure = 0.6; // 0..1 in the middle of the stroke
  double pause_before_s = -1;  // hover time before this stroke; < 0: VirtualPenOptions::pause_s
};

struct VirtualPenOptions {
  double speed_mm_s = 120;  // along the path while in contact
  double rate_hz = 200;
  double pause_s = 0.25;    // hover between strokes, unless a stroke says otherwise
  double tilt_x_deg = 20, tilt_y_deg = -10;
};

// The device the virtual pen is (axes like an Intuos Pro M: 224 x 140 mm, 200 units/mm).
EvdevDevice virtual_pen_device();

// The recording of the strokes drawn one after the other within one proximity period.
EvdevRecording draw_with_virtual_pen(const std::vector<VirtualPenStroke>& strokes, const VirtualPenOptions& options = {});

}  // namespace hexpen::input
