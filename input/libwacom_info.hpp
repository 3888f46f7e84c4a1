#pragma once
// What libwacom's database knows of a tablet: its name, model and the styli it supports.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexpen::input {

struct LibwacomInfo {
  std::string name;    // "Wacom Intuos Pro M"
  std::string model;   // "PTH-651", empty when libwacom has none
  std::vector<std::string> styli;
};

// Empty when libwacom does not know the USB (or Bluetooth) ID.
std::optional<LibwacomInfo> lookup_libwacom(std::uint16_t vendor, std::uint16_t product);

}  // namespace hexpen::input
