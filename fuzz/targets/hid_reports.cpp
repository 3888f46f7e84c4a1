// HID report descriptors and the report decoders (generic and Wacom vendor protocols).
#include <span>

#include "fuzz/targets.hpp"
#include "input/evdev_recording.hpp"
#include "input/pen_report_decoder.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::fuzz {
namespace {

// Feeds the bytes as reports of lengths taken from the data itself (one length byte each).
void feed_reports(input::PenReportDecoder& decoder, std::span<const std::uint8_t> rest) {
  std::int64_t t = 0;
  while (!rest.empty()) {
    const std::size_t n = std::min<std::size_t>(rest[0], rest.size() - 1);
    decoder.decode(rest.subspan(1, n), t += 5000);
    rest = rest.subspan(1 + n);
  }
}

}  // namespace

// Layout: [descriptor length: 2 bytes] [descriptor] then [len][report] ...
int hid_descriptor(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t n = std::min<std::size_t>(std::size_t(data[0]) | std::size_t(data[1]) << 8, size - 2);
  const std::span<const std::uint8_t> descriptor(data + 2, n);
  try {
    // A vendor and product no vendor protocol claims: the generic, descriptor-driven decoder.
    auto decoder = input::make_pen_report_decoder(0x1234, 0x5678, descriptor, "fuzz");
    if (decoder) feed_reports(*decoder, std::span<const std::uint8_t>(data + 2 + n, size - 2 - n));
  } catch (const input::RecordingError&) {
  }
  return 0;
}

// Layout: [Wacom product ID: 2 bytes] then [len][report] ...
int wacom_reports(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::uint16_t product = std::uint16_t(data[0] | data[1] << 8);
  try {
    auto decoder = input::make_pen_report_decoder(input::kWacomVendor, product, {}, "fuzz");
    if (decoder) feed_reports(*decoder, std::span<const std::uint8_t>(data + 2, size - 2));
  } catch (const input::RecordingError&) {
  }
  return 0;
}

}  // namespace hexpen::fuzz
