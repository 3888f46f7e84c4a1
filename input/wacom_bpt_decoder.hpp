#pragma once
// The Wacom Bamboo Pen & Touch pen protocol (Bamboo Pen, Intuos PT, Intuos S/M of 2015), decoded
// as wacom_bpt_pen does. Report ID 2, 9 or 10 bytes:
//   byte 1: bit 7 in range, bit 6 in proximity (position valid), bit 5 ready (pressure and
//           buttons valid), bit 3 eraser, bit 0 tip, bit 1 barrel 1, bit 2 barrel 2;
//   bytes 2-3, 4-5: X and Y little-endian; bytes 6-7: pressure little-endian;
//   byte 8: distance counted up from the top of the range (reported inverted).
#include "input/pen_report_decoder.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {

class WacomBptDecoder : public PenReportDecoder {
 public:
  explicit WacomBptDecoder(const WacomModel& model) : model_(model) {}
  std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) override;
  std::int32_t last_raw_pressure() const override { return last_raw_pressure_; }
  bool has_tilt() const override { return false; }
  const char* protocol() const override { return "wacom-bpt"; }

 private:
  WacomModel model_;
  bool reporting_ = false;  // a position has been seen since the tool came into range
  Tool tool_ = Tool::Pen;
  double x_mm_ = 0, y_mm_ = 0;
  std::int32_t last_raw_pressure_ = 0;
};

}  // namespace hexpen::input
