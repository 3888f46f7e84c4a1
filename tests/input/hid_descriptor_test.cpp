#include "input/hid_descriptor.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "input/evdev_recording.hpp"
#include "input/hid_pen_decoder.hpp"
#include "tests/input/pen_descriptor.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

const HidField* find(const HidDescriptor& d, std::uint32_t usage) {
  for (const auto& f : d.fields)
    if (f.usage == usage) return &f;
  return nullptr;
}

TEST(HidDescriptor, PlacesEachFieldWithItsRangesAndUnits) {
  auto d = parse_hid_descriptor(test::pen_descriptor(), "pen");
  EXPECT_TRUE(d.uses_report_ids);
  const HidField* tip = find(d, hid_usage(0x0D, 0x42));
  ASSERT_TRUE(tip);
  EXPECT_EQ(tip->report_id, 1);
  EXPECT_EQ(tip->bit_offset, 0u);
  EXPECT_EQ(tip->bit_size, 1u);
  EXPECT_TRUE(tip->in_collection(hid_usage(0x0D, 0x20)));  // Stylus
  const HidField* in_range = find(d, hid_usage(0x0D, 0x32));
  ASSERT_TRUE(in_range);
  EXPECT_EQ(in_range->bit_offset, 5u);
  const HidField* x = find(d, hid_usage(0x01, 0x30));
  ASSERT_TRUE(x);
  EXPECT_EQ(x->bit_offset, 8u);
  EXPECT_EQ(x->bit_size, 16u);
  EXPECT_EQ(x->logical_max, 10000);
  EXPECT_EQ(x->unit, 0x13u);
  EXPECT_EQ(x->unit_exponent, -3);
  const HidField* tilt_y = find(d, hid_usage(0x0D, 0x3E));
  ASSERT_TRUE(tilt_y);
  EXPECT_EQ(tilt_y->logical_min, -9000);
  EXPECT_EQ(tilt_y->logical_max, 9000);
  EXPECT_EQ(tilt_y->unit_exponent, -2);
  EXPECT_EQ(tilt_y->bit_offset, 72u);
  EXPECT_EQ(d.input_report_bytes(1), 12u);
}

TEST(HidDescriptor, ExtractsSignedAndUnsignedValues) {
  auto d = parse_hid_descriptor(test::pen_descriptor(), "pen");
  auto report = test::pen_report(0x21, 5000, 4000, 4095, -4500, 9000);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x01, 0x30)), report, true), 5000);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x0D, 0x3D)), report, true), -4500);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x0D, 0x32)), report, true), 1);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x0D, 0x42)), report, true), 1);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x0D, 0x44)), report, true), 0);
  std::vector<std::uint8_t> short_report(report.begin(), report.begin() + 3);
  EXPECT_EQ(hid_field_value(*find(d, hid_usage(0x0D, 0x3E)), short_report, true), 0);
}

TEST(HidDescriptor, NamesTheByteOfAMalformedItem) {
  auto expect_error = [](std::vector<std::uint8_t> bytes, const char* where) {
    try {
      parse_hid_descriptor(bytes, "dev");
      ADD_FAILURE() << "accepted";
    } catch (const RecordingError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  expect_error({0x05, 0x0D, 0x26, 0xFF}, "byte 2: item runs past the end");
  expect_error({0xB4}, "byte 0: Pop without Push");
  expect_error({0xC0}, "byte 0: End Collection without Collection");
  expect_error({0x85, 0x00}, "byte 0: report ID out of range");
  expect_error({0x76, 0x01, 0x01, 0x95, 0x01, 0x81, 0x02}, "byte 5: report size above 256 bits");
  expect_error({0xFE, 0x05}, "truncated long item");
}

std::vector<std::uint8_t> read_binary(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(HidDescriptor, ParsesEveryRealPenDescriptor) {
  const auto dir = test::shared_data("tablet/wacom-hid-descriptors/rdesc");
  HEXPEN_REQUIRE_SHARED(dir);
  int files = 0, with_pen = 0, with_tilt = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".bin") continue;
    ++files;
    auto d = parse_hid_descriptor(read_binary(entry.path()), entry.path().filename().string());
    HidPenDecoder decoder(d);
    with_pen += decoder.has_pen();
    EXPECT_TRUE(decoder.has_pen()) << entry.path().filename();
    with_tilt += decoder.has_tilt();
  }
  EXPECT_EQ(files, 267);
  RecordProperty("with_pen", with_pen);
  RecordProperty("with_tilt", with_tilt);
  // Every one of them describes a pen (that is why it was collected).
  EXPECT_EQ(with_pen, files);
}

}  // namespace
}  // namespace hexpen::input
