#include "input/wacom_graphire_decoder.hpp"

#include <algorithm>

namespace hexpen::input {

std::optional<PenSample> WacomGraphireDecoder::decode(std::span<const std::uint8_t> d, std::int64_t time_us) {
  const bool bluetooth = model_.protocol == WacomProtocol::GraphireBt;
  if (d.size() < 8 || d[0] != (bluetooth ? 3 : 2)) return std::nullopt;
  const bool prox = d[1] & 0x80;
  if (!prox && !in_proximity_) return std::nullopt;
  PenSample s;
  s.time_us = time_us;
  if (!prox) {  // the proximity-out sample
    in_proximity_ = false;
    return s;
  }
  if (!in_proximity_) {  // the tool is chosen when it comes into proximity
    const int kind = (d[1] >> 5) & 3;
    tool_ = kind == 0 ? Tool::Pen : kind == 1 ? Tool::Eraser : Tool::Mouse;
  }
  in_proximity_ = true;
  s.in_proximity = true;
  s.tool = tool_;
  s.x_mm = double(d[2] | d[3] << 8) / model_.units_per_mm;
  s.y_mm = double(d[4] | d[5] << 8) / model_.units_per_mm;
  if (tool_ == Tool::Mouse) {
    last_raw_pressure_ = 0;
    return s;
  }
  last_raw_pressure_ = bluetooth ? (d[6] | (d[1] & 0x08) << 5) : (d[6] | (d[7] & 0x03) << 8);
  s.pressure = std::min(1.0, double(last_raw_pressure_) / model_.pressure_max);
  s.contact = d[1] & 0x01;
  s.buttons = pen_buttons(s.contact, d[1] & 0x02, d[1] & 0x04);
  return s;
}

}  // namespace hexpen::input
