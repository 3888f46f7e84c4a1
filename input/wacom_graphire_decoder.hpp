#pragma once
// The Wacom Graphire protocol (Graphire 1-4, Bamboo Fun and Bamboo One; Graphire Bluetooth with
// report ID 3), decoded as wacom_graphire_irq does. Report ID 2, 8 bytes:
//   byte 1: bit 7 in proximity, bits 5-6 tool (0 pen, 1 eraser, 2-3 mouse), bit 0 tip,
//           bit 1 barrel 1, bit 2 barrel 2 (Bluetooth: bit 3 is the pressure's ninth bit);
//   bytes 2-3, 4-5: X and Y little-endian; byte 6 and byte 7 bits 0-1: pressure.
#include "input/pen_report_decoder.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {

class WacomGraphireDecoder : public PenReportDecoder {
 public:
  explicit WacomGraphireDecoder(const WacomModel& model) : model_(model) {}
  std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) override;
  std::int32_t last_raw_pressure() const override { return last_raw_pressure_; }
  bool has_tilt() const override { return false; }
  const char* protocol() const override { return "wacom-graphire"; }

 private:
  WacomModel model_;
  bool in_proximity_ = false;
  Tool tool_ = Tool::None;
  std::int32_t last_raw_pressure_ = 0;
};

}  // namespace hexpen::input
