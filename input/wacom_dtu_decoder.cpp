#include "input/wacom_dtu_decoder.hpp"

#include <algorithm>

namespace hexpen::input {

std::optional<PenSample> WacomDtuDecoder::decode(std::span<const std::uint8_t> d, std::int64_t time_us) {
  const bool dtus = model_.protocol == WacomProtocol::Dtus;
  if (d.size() < 8 || d[0] != (dtus ? 17 : 2)) return std::nullopt;
  const bool prox = dtus ? (d[1] & 0x80) : (d[1] & 0x20);
  PenSample s;
  s.time_us = time_us;
  if (!prox) {
    if (!in_proximity_) return std::nullopt;
    in_proximity_ = false;
    return s;  // the proximity-out sample
  }
  if (dtus) {
    const int kind = (d[1] >> 3) & 3;
    if (kind == 1) tool_ = Tool::Eraser;
    else if (kind == 2) tool_ = Tool::Pen;
  } else {
    tool_ = d[1] & 0x0c ? Tool::Eraser : Tool::Pen;
  }
  in_proximity_ = true;
  s.in_proximity = true;
  s.tool = tool_;
  if (dtus) {
    s.x_mm = double(d[3] << 8 | d[4]) / model_.units_per_mm;
    s.y_mm = double(d[5] << 8 | d[6]) / model_.units_per_mm;
    last_raw_pressure_ = (d[1] & 0x03) << 8 | d[2];
    s.contact = last_raw_pressure_ > 10;
    s.buttons = pen_buttons(s.contact, d[1] & 0x20, d[1] & 0x40);
  } else {
    s.x_mm = double(d[2] | d[3] << 8) / model_.units_per_mm;
    s.y_mm = double(d[4] | d[5] << 8) / model_.units_per_mm;
    last_raw_pressure_ = (d[7] & 0x01) << 8 | d[6];
    s.contact = d[1] & 0x05;
    s.buttons = pen_buttons(s.contact, d[1] & 0x02, d[1] & 0x10);
  }
  s.pressure = std::min(1.0, double(last_raw_pressure_) / model_.pressure_max);
  return s;
}

}  // namespace hexpen::input
