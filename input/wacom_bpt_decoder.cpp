#include "input/wacom_bpt_decoder.hpp"

#include <algorithm>

namespace hexpen::input {

std::optional<PenSample> WacomBptDecoder::decode(std::span<const std::uint8_t> d, std::int64_t time_us) {
  if (d.size() < 9 || d[0] != 2) return std::nullopt;
  const bool range = d[1] & 0x80, prox = d[1] & 0x40, ready = d[1] & 0x20;
  PenSample s;
  s.time_us = time_us;
  if (prox) {
    x_mm_ = double(d[2] | d[3] << 8) / model_.units_per_mm;
    y_mm_ = double(d[4] | d[5] << 8) / model_.units_per_mm;
    tool_ = d[1] & 0x08 ? Tool::Eraser : Tool::Pen;
    reporting_ = true;
  }
  if (!reporting_) return std::nullopt;  // in range, but no position yet
  if (!range) {
    reporting_ = false;
    return s;  // the proximity-out sample
  }
  s.in_proximity = true;
  s.tool = tool_;
  s.x_mm = x_mm_;
  s.y_mm = y_mm_;
  last_raw_pressure_ = ready ? (d[6] | d[7] << 8) : 0;
  s.pressure = std::min(1.0, double(last_raw_pressure_) / model_.pressure_max);
  s.distance = d[8] <= model_.distance_max ? model_.distance_max - d[8] : 0;
  if (ready) {
    s.contact = d[1] & 0x01;
    s.buttons = pen_buttons(s.contact, d[1] & 0x02, d[1] & 0x04);
  }
  return s;
}

}  // namespace hexpen::input
