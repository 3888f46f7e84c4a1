#pragma once
// One decoder per wire format of HID pen reports, behind one interface: the generic digitizer
// decoder (descriptor-driven) and the Wacom vendor protocols the Linux wacom driver knows.
// make_pen_report_decoder() picks the right one for a device, as the kernel would.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "input/pen_sample.hpp"

namespace hexpen::input {

class PenReportDecoder {
 public:
  virtual ~PenReportDecoder() = default;
  // A sample for each pen report while a tool is in proximity, and one (in_proximity false) for
  // the report that takes it out; nothing for other reports (pad, touch, status, unknown IDs).
  virtual std::optional<PenSample> decode(std::span<const std::uint8_t> report, std::int64_t time_us) = 0;
  virtual std::int32_t last_raw_pressure() const = 0;
  virtual bool has_tilt() const = 0;
  virtual const char* protocol() const = 0;  // "hid-generic", "wacom-intuos", ...
};

// The decoder for a HID device, or null when no decoder knows its reports. Throws
// RecordingError naming `source` when the report descriptor is malformed.
std::unique_ptr<PenReportDecoder> make_pen_report_decoder(std::uint16_t vendor, std::uint16_t product,
                                                          std::span<const std::uint8_t> report_descriptor,
                                                          const std::string& source);

}  // namespace hexpen::input
