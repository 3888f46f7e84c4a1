#pragma once
// The Wacom Intuos protocol (Intuos 1/2/3/4/5, Intuos Pro 2013, Cintiq 21UX/21UX2/12WX/22HD/24HD,
// DTK): vendor reports that the report descriptor does not describe, decoded as the Linux wacom
// driver does (wacom_intuos_irq). Report ID 2 (or 16 on newer Cintiqs), 10 bytes:
//   byte 1: 0xc0-0xc3 tool enters proximity (bytes 2..8 carry the tool ID and serial),
//           0x20/0x21 in range (hovering too high to report), 0x80/0x81 tool leaves;
//           otherwise a data packet whose type is bits 1..4, bit 1 barrel 1, bit 2 barrel 2,
//           bit 0 the pressure's lowest bit.
//   bytes 2-3, 4-5: X and Y big-endian (Intuos3 and later add a 17th bit from byte 9);
//   bytes 6-7: pressure (10 or 11 bits); bytes 7-8: tilt X and Y, 7 bits each, centred on 64;
//   byte 9: hover distance.
// Data packets before an enter packet are dropped (the tool is unknown), as the driver does.
#include <cstdint>
#include <optional>
#include <span>

#include "input/pen_report_decoder.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {

class WacomIntuosDecoder : public PenReportDecoder {
 public:
  explicit WacomIntuosDecoder(const WacomModel& model) : model_(model) {}

  std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) override;
  std::int32_t last_raw_pressure() const override { return last_raw_pressure_; }
  bool has_tilt() const override { return true; }
  const char* protocol() const override { return "wacom-intuos"; }

 private:
  WacomModel model_;
  std::uint32_t tool_id_ = 0;  // 0: no tool in proximity
  std::uint32_t serial_ = 0;
  Tool tool_ = Tool::None;
  std::int32_t last_raw_pressure_ = 0;
  PenSample last_pen_;  // the last pen packet of the tool in proximity
};

// The tool kind of an Intuos tool ID (the driver's table of pens, erasers, airbrushes...).
Tool wacom_intuos_tool(std::uint32_t tool_id);

}  // namespace hexpen::input
