#include "input/stroke_smoothing.hpp"

namespace hexpen::input {

PenSample StrokeSmoother::apply(const PenSample& sample) {
  PenSample out = sample;
  if (!primed_ || !sample.contact) {
    x_ = sample.x_mm, y_ = sample.y_mm;
    primed_ = sample.contact;
    return out;
  }
  x_ += alpha_ * (sample.x_mm - x_);
  y_ += alpha_ * (sample.y_mm - y_);
  out.x_mm = x_, out.y_mm = y_;
  return out;
}

}  // namespace hexpen::input
