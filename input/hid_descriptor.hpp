#pragma once
// A parsed HID report descriptor: every input, output and feature field with its report ID,
// position, usage, ranges and unit, and the collections it sits in (HID 1.11, section 6.2.2).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hexpen::input {

// Usage = page << 16 | id.
constexpr std::uint32_t hid_usage(std::uint16_t page, std::uint16_t id) {
  return static_cast<std::uint32_t>(page) << 16 | id;
}

struct HidField {
  enum class Kind : std::uint8_t { Input, Output, Feature };
  Kind kind = Kind::Input;
  std::uint8_t report_id = 0;      // 0 when the device uses no report IDs
  std::uint32_t bit_offset = 0;    // from the start of the report, after the report ID byte
  std::uint32_t bit_size = 0;
  std::uint32_t usage = 0;         // variable fields; arrays keep their first usage
  bool variable = true, constant = false, relative = false;
  std::int32_t logical_min = 0, logical_max = 0;
  std::int32_t physical_min = 0, physical_max = 0;
  std::uint32_t unit = 0;
  std::int8_t unit_exponent = 0;
  std::vector<std::uint32_t> collections;  // usages of the enclosing collections, outermost first

  bool signed_values() const { return logical_min < 0; }
  bool in_collection(std::uint32_t collection_usage) const;
};

struct HidDescriptor {
  std::vector<HidField> fields;
  bool uses_report_ids = false;
  // Bytes of an input report with this ID, report ID byte included.
  std::size_t input_report_bytes(std::uint8_t report_id) const;
};

// Throws RecordingError ("SOURCE: report descriptor byte N: ...") on a malformed descriptor.
HidDescriptor parse_hid_descriptor(std::span<const std::uint8_t> bytes, const std::string& source);

// The field's raw value in a report (report ID byte included in `report` when the device uses
// IDs), sign-extended when the field is signed; 0 when the report is too short.
std::int32_t hid_field_value(const HidField& field, std::span<const std::uint8_t> report,
                             bool uses_report_ids);

}  // namespace hexpen::input
