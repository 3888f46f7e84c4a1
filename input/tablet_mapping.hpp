#pragma once
// Maps tablet space (mm) to a window rectangle (pixels), as a tablet driver's "map to window"
// with "keep proportions": the tablet area is rotated to match how the tablet lies, then the
// largest part of it with the window's aspect ratio, centred, covers the window.
#include <utility>

#include "input/pen_sample.hpp"

namespace hexpen::input {

struct ScreenPoint {
  double x = 0, y = 0;  // pixels, origin top-left
};

struct WindowRect {
  double x = 0, y = 0, width = 1, height = 1;
};

class TabletMapping {
 public:
  // `rotation_deg` is 0, 90, 180 or 270: the tablet turned clockwise (left-handed use is 180).
  TabletMapping(double tablet_width_mm, double tablet_height_mm, WindowRect window, int rotation_deg = 0);
  ScreenPoint map(double x_mm, double y_mm) const;
  // The tablet point (mm) that maps to a window pixel: what the virtual pen draws to put a
  // stroke at a place on the screen.
  std::pair<double, double> unmap(ScreenPoint pixel) const;

 private:
  double tablet_w_, tablet_h_;
  WindowRect window_;
  int rotation_;
  double used_w_, used_h_, offset_u_, offset_v_;  // the cropped area in rotated tablet space
};

}  // namespace hexpen::input
