#pragma once
// Decodes the pen reports of a HID digitizer from its report descriptor alone: usage page 0x0D
// (Digitizers) and Wacom's vendor mirror 0xFF0D, X/Y on Generic Desktop 0x01 or Wacom's
// mirrors of it (0xFF0D:0130 and 0xFF01). Devices whose reports are not self-describing (most Wacom USB tablets before 2017)
// need their vendor protocol instead; has_pen() is false for them.
//
// Quirks, each named and tested:
//   kInRangeFromContact     a device that drops In Range while the tip touches (Goodix GXTP)
//                           stays in proximity while in contact.
//   kEraserWithoutInvert    a descriptor with Eraser but no Invert uses Eraser as the second
//                           barrel button (XP-Pen Artist series), not as the eraser end.
//   kSecondTipSwitchButton  a second Tip Switch in a pen report is the upper barrel button
//                           (Huion Kamvas).
#include <cstdint>
#include <optional>
#include <span>

#include "input/hid_descriptor.hpp"
#include "input/pen_report_decoder.hpp"

namespace hexpen::input {

class HidPenDecoder : public PenReportDecoder {
 public:
  explicit HidPenDecoder(const HidDescriptor& descriptor);
  // Holds pointers into its own copy of the descriptor: not copyable or movable.
  HidPenDecoder(const HidPenDecoder&) = delete;
  HidPenDecoder& operator=(const HidPenDecoder&) = delete;

  bool has_pen() const { return !pens_.empty(); }
  bool has_tilt() const override;
  const char* protocol() const override { return "hid-generic"; }

  // A sample for a pen report while the pen is in proximity, and one (in_proximity false) for
  // the report that takes it out; nothing for other reports.
  std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) override;
  // The raw pressure of the last pen report decoded.
  std::int32_t last_raw_pressure() const override { return last_raw_pressure_; }

 private:
  struct Axis {
    const HidField* field = nullptr;
    double scale = 1;  // physical units per logical unit, then to mm or degrees
    double offset = 0;
  };
  struct PenReport {
    std::uint8_t report_id = 0;
    Axis x, y, tilt_x, tilt_y;
    const HidField* pressure = nullptr;
    const HidField* in_range = nullptr;
    const HidField* tip = nullptr;
    const HidField* second_tip = nullptr;
    const HidField* barrel = nullptr;
    const HidField* secondary_barrel = nullptr;
    const HidField* invert = nullptr;
    const HidField* eraser = nullptr;
    const HidField* serial = nullptr;
    bool eraser_is_button = false;
  };

  HidDescriptor descriptor_;
  std::vector<PenReport> pens_;
  bool in_proximity_ = false;
  std::int32_t last_raw_pressure_ = 0;
};

}  // namespace hexpen::input
