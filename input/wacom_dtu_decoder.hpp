#pragma once
// The Wacom DTU display tablets' protocols, decoded as wacom_dtu_irq and wacom_dtus_irq do.
//   DTU (report ID 2): byte 1 bit 5 in proximity, bits 2-3 eraser, bits 0/2 tip, bit 1
//     barrel 1, bit 4 barrel 2; X, Y little-endian at bytes 2, 4; pressure byte 6 and bit 0
//     of byte 7.
//   DTUS (report ID 17): byte 1 bit 7 in proximity, bits 3-4 tool (1 eraser, 2 pen), bit 5
//     barrel 1, bit 6 barrel 2, bits 0-1 and byte 2 the pressure; X, Y big-endian at bytes 3, 5;
//     tip when the pressure exceeds 10.
#include "input/pen_report_decoder.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {

class WacomDtuDecoder : public PenReportDecoder {
 public:
  explicit WacomDtuDecoder(const WacomModel& model) : model_(model) {}
  std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) override;
  std::int32_t last_raw_pressure() const override { return last_raw_pressure_; }
  bool has_tilt() const override { return false; }
  const char* protocol() const override {
    return model_.protocol == WacomProtocol::Dtus ? "wacom-dtus" : "wacom-dtu";
  }

 private:
  WacomModel model_;
  bool in_proximity_ = false;
  Tool tool_ = Tool::Pen;
  std::int32_t last_raw_pressure_ = 0;
};

}  // namespace hexpen::input
