#include "input/virtual_pen.hpp"

#include <linux/input-event-codes.h>

#include <algorithm>
#include <cmath>

namespace hexpen::input {
namespace {

constexpr int kUnitsPerMm = 200;
constexpr int kMaxPressure = 8191;
constexpr double kTiltUnitsPerDeg = 57.0 * 3.14159265358979323846 / 180;  // resolution 57/rad

class Writer {
 public:
  explicit Writer(EvdevRecording& r, double rate_hz) : r_(r), frame_us_(std::int64_t(1e6 / rate_hz)) {}
  void set(std::uint16_t type, std::uint16_t code, int value) { r_.events.push_back({t_, type, code, value}); }
  void frame() {
    set(EV_MSC, MSC_SERIAL, 0x1234abcd);
    set(EV_SYN, SYN_REPORT, 0);
    t_ += frame_us_;
  }
  void position(double x_mm, double y_mm) {
    set(EV_ABS, ABS_X, int(std::lround(x_mm * kUnitsPerMm)));
    set(EV_ABS, ABS_Y, int(std::lround(y_mm * kUnitsPerMm)));
  }
  double frame_s() const { return frame_us_ * 1e-6; }

 private:
  EvdevRecording& r_;
  std::int64_t t_ = 0, frame_us_;
};

// The path's point at arc length s.
VirtualPenStroke::Point along(const std::vector<VirtualPenStroke::Point>& path, double s) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x_mm - path[i].x_mm, dy = path[i + 1].y_mm - path[i].y_mm;
    const double len = std::hypot(dx, dy);
    if (s <= len && len > 0) return {path[i].x_mm + dx * s / len, path[i].y_mm + dy * s / len};
    s -= len;
  }
  return path.back();
}

double length(const std::vector<VirtualPenStroke::Point>& path) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    l += std::hypot(path[i + 1].x_mm - path[i].x_mm, path[i + 1].y_mm - path[i].y_mm);
  return l;
}

}  // namespace

EvdevDevice virtual_pen_device() {
  EvdevDevice d;
  d.name = "hexpen virtual pen";
  d.bustype = 0x03, d.vendor = 0x056a, d.product = 0x0315, d.version = 0x0110;
  d.abs[ABS_X] = {0, 224 * kUnitsPerMm, 4, 0, kUnitsPerMm};
  d.abs[ABS_Y] = {0, 140 * kUnitsPerMm, 4, 0, kUnitsPerMm};
  d.abs[ABS_PRESSURE] = {0, kMaxPressure, 0, 0, 0};
  d.abs[ABS_DISTANCE] = {0, 63, 0, 0, 0};
  d.abs[ABS_TILT_X] = {-64, 63, 0, 0, 57};
  d.abs[ABS_TILT_Y] = {-64, 63, 0, 0, 57};
  d.keys = {BTN_TOOL_PEN, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2};
  return d;
}

EvdevRecording draw_with_virtual_pen(const std::vector<VirtualPenStroke>& strokes, const VirtualPenOptions& opt) {
  EvdevRecording r;
  r.device = virtual_pen_device();
  Writer w(r, opt.rate_hz);
  bool first = true;
  VirtualPenStroke::Point last;
  for (const auto& stroke : strokes) {
    if (stroke.path.empty()) continue;
    const auto start = stroke.path.front(), end = stroke.path.back();
    if (!first) {  // hover over to the next stroke's start
      const double pause = stroke.pause_before_s >= 0 ? stroke.pause_before_s : opt.pause_s;
      const int hover = std::max(1, int(pause / w.frame_s()));
      for (int i = 1; i <= hover; ++i) {
        w.position(last.x_mm + (start.x_mm - last.x_mm) * i / hover, last.y_mm + (start.y_mm - last.y_mm) * i / hover);
        w.set(EV_ABS, ABS_DISTANCE, 12);
        w.frame();
      }
    }
    // Hover in (or over) the start, the button pressed before the tip goes down.
    for (int i = 0; i < 3; ++i) {
      w.position(start.x_mm, start.y_mm);
      w.set(EV_ABS, ABS_DISTANCE, 10 - 3 * i);
      if (first && i == 0) {
        w.set(EV_ABS, ABS_TILT_X, int(std::lround(opt.tilt_x_deg * kTiltUnitsPerDeg)));
        w.set(EV_ABS, ABS_TILT_Y, int(std::lround(opt.tilt_y_deg * kTiltUnitsPerDeg)));
        w.set(EV_ABS, ABS_MISC, 0x0802);
        w.set(EV_KEY, BTN_TOOL_PEN, 1);
        first = false;
      }
      if (i == 2 && stroke.barrel) w.set(EV_KEY, BTN_STYLUS, 1);
      w.frame();
    }
    // Contact: pressure ramps up over the first frames and down over the last ones.
    const double total = length(stroke.path);
    const int frames = std::max(2, int(std::ceil(total / (opt.speed_mm_s * w.frame_s()))));
    const int ramp = std::min(4, frames / 2);
    for (int f = 0; f <= frames; ++f) {
      const auto p = along(stroke.path, total * f / frames);
      w.position(p.x_mm, p.y_mm);
      const double up = std::min({1.0, double(f + 1) / (ramp + 1), double(frames - f + 1) / (ramp + 1)});
      w.set(EV_ABS, ABS_PRESSURE, std::max(1, int(std::lround(stroke.pressure * up * kMaxPressure))));
      w.set(EV_ABS, ABS_DISTANCE, 0);
      if (f == 0) w.set(EV_KEY, BTN_TOUCH, 1);
      w.frame();
    }
    w.position(end.x_mm, end.y_mm);
    w.set(EV_ABS, ABS_PRESSURE, 0);
    w.set(EV_KEY, BTN_TOUCH, 0);
    w.set(EV_ABS, ABS_DISTANCE, 5);
    w.frame();
    if (stroke.barrel) {
      w.set(EV_KEY, BTN_STYLUS, 0);
      w.frame();
    }
    last = end;
  }
  if (!first) {
    w.set(EV_ABS, ABS_DISTANCE, 63);
    w.set(EV_ABS, ABS_MISC, 0);
    w.set(EV_KEY, BTN_TOOL_PEN, 0);
    w.frame();
  }
  return r;
}

}  // namespace hexpen::input
