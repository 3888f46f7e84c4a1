#pragma once
// Position smoothing for live ink. An exponential moving average: at a constant speed its output
// trails the pen by (1 - alpha) / alpha report intervals, so alpha 0.5 trails by exactly one
// (5 ms at 200 Hz), less than libinput's 4-sample average (1.5 intervals). Pressure and tilt pass
// through; the first sample of a stroke resets the filter.
#include "input/pen_sample.hpp"

namespace hexpen::input {

class StrokeSmoother {
 public:
  explicit StrokeSmoother(double alpha = 0.5) : alpha_(alpha) {}
  PenSample apply(const PenSample& sample);
  void reset() { primed_ = false; }
  // Report intervals the output trails a pen moving at constant speed.
  double lag_intervals() const { return (1 - alpha_) / alpha_; }

 private:
  double alpha_;
  bool primed_ = false;
  double x_ = 0, y_ = 0;
};

// The lag in report intervals of a smoother on a straight stroke at constant speed, measured
// from its output (not from the formula): used to check both ours and libinput's.
template <typename Smoother>
double measure_lag_intervals(Smoother& smoother, int samples = 400) {
  PenSample s;
  s.in_proximity = s.contact = true;
  double last_lag = 0;
  for (int i = 0; i < samples; ++i) {
    s.x_mm = i * 0.5;  // 0.5 mm per report
    s.time_us = i * 5000;
    PenSample out = smoother.apply(s);
    last_lag = (s.x_mm - out.x_mm) / 0.5;
  }
  return last_lag;
}

}  // namespace hexpen::input
