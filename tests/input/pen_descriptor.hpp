#pragma once
// A report descriptor written for these tests: one pen (report ID 1) with tip, barrel, invert,
// eraser and in-range bits, X/Y in thousandths of an inch over 10 x 8 inches, 12-bit pressure,
// and tilt in hundredths of a degree (-90..90).
#include <cstdint>
#include <vector>

namespace hexpen::test {

inline std::vector<std::uint8_t> pen_descriptor(bool with_invert = true, bool with_in_range = true) {
  std::vector<std::uint8_t> d = {
      0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01,  // Digitizer / Pen / Application
      0x85, 0x01,                          // Report ID 1
      0x09, 0x20, 0xA1, 0x00,              // Stylus / Physical
      0x09, 0x42, 0x09, 0x44,              // Tip Switch, Barrel Switch
      0x09, 0x5A,                          // Secondary Barrel Switch
      // Invert and In Range, or usage 0 (undefined, ignored) in their place
      0x09, with_invert ? std::uint8_t{0x3C} : std::uint8_t{0x00},
      0x09, 0x45,                          // Eraser
      0x09, with_in_range ? std::uint8_t{0x32} : std::uint8_t{0x00},
      0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x06, 0x81, 0x02,
      0x95, 0x02, 0x81, 0x03,              // 2 bits of padding
      0x05, 0x01, 0x09, 0x30,              // Generic Desktop / X
      0x75, 0x10, 0x95, 0x01, 0x55, 0x0D, 0x65, 0x13,  // 16 bits, 10^-3 inch
      0x26, 0x10, 0x27, 0x35, 0x00, 0x46, 0x10, 0x27, 0x81, 0x02,
      0x09, 0x31, 0x26, 0x40, 0x1F, 0x46, 0x40, 0x1F, 0x81, 0x02,  // Y: 0..8000
      0x05, 0x0D, 0x09, 0x30,              // Tip Pressure
      0x55, 0x00, 0x65, 0x00, 0x26, 0xFF, 0x0F, 0x45, 0x00, 0x81, 0x02,
      0x09, 0x3D, 0x09, 0x3E,              // X Tilt, Y Tilt
      0x16, 0xD8, 0xDC, 0x26, 0x28, 0x23, 0x36, 0xD8, 0xDC, 0x46, 0x28, 0x23,
      0x65, 0x14, 0x55, 0x0E, 0x95, 0x02, 0x81, 0x02,
      0xC0, 0xC0};
  return d;
}

// bits: tip 1, barrel 2, secondary barrel 4, invert 8, eraser 16, in range 32.
inline std::vector<std::uint8_t> pen_report(std::uint8_t bits, int x, int y, int pressure, int tilt_x,
                                            int tilt_y) {
  auto lo = [](int v) { return static_cast<std::uint8_t>(v & 0xff); };
  auto hi = [](int v) { return static_cast<std::uint8_t>((v >> 8) & 0xff); };
  return {0x01, bits, lo(x), hi(x), lo(y), hi(y), lo(pressure), hi(pressure),
          lo(tilt_x), hi(tilt_x), lo(tilt_y), hi(tilt_y)};
}

}  // namespace hexpen::test
