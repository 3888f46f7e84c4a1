#include "input/evemu_reader.hpp"

#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <sstream>

#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

EvdevRecording parse(const std::string& text) {
  std::istringstream in(text);
  return read_evemu(in, "test.evemu");
}

TEST(EvemuReader, ReadsTheDeviceHeaderAndEvents) {
  auto rec = read_evemu_file(test::source_path("tests/input/fixtures/pen_two_strokes.evemu"));
  EXPECT_EQ(rec.device.name, "hexpen virtual pen");
  EXPECT_EQ(rec.device.vendor, 0x056a);
  EXPECT_EQ(rec.device.product, 0x0315);
  ASSERT_TRUE(rec.device.has_abs(ABS_X));
  EXPECT_EQ(rec.device.abs.at(ABS_X).maximum, 44704);
  EXPECT_EQ(rec.device.abs.at(ABS_X).resolution, 200);
  EXPECT_EQ(rec.device.abs.at(ABS_TILT_X).minimum, -64);
  EXPECT_TRUE(rec.device.has_key(BTN_TOOL_PEN));
  EXPECT_TRUE(rec.device.has_key(BTN_TOOL_RUBBER));
  EXPECT_TRUE(rec.device.has_key(BTN_TOUCH));
  EXPECT_TRUE(rec.device.has_key(BTN_STYLUS2));
  EXPECT_FALSE(rec.device.has_key(BTN_TOOL_MOUSE));
  ASSERT_EQ(rec.events.size(), 30u);
  EXPECT_EQ(rec.events[6].time_us, 5000);
  EXPECT_EQ(rec.events[6].code, ABS_X);
  EXPECT_EQ(rec.events[6].value, 10100);
}

TEST(EvemuReader, KeepsMicrosecondTimestampsExactly) {
  auto rec = parse("E: 1234.000007 0001 014a 0001\nE: 1234.5 0000 0000 0000\n");
  ASSERT_EQ(rec.events.size(), 2u);
  EXPECT_EQ(rec.events[0].time_us, 1234000007);
  EXPECT_EQ(rec.events[1].time_us, 1234500000);
}

TEST(EvemuReader, NamesTheLineOfAMalformedEvent) {
  try {
    parse("N: pen\nE: 0.000000 0003 0000 85450\nE: 0.1 0003 zz 1\n");
    FAIL() << "expected a RecordingError";
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find("test.evemu:3:"), std::string::npos) << e.what();
  }
}

TEST(EvemuReader, RejectsTruncatedAndOutOfRangeLines) {
  EXPECT_THROW(parse("E: 0.000000 0003 0000\n"), RecordingError);
  EXPECT_THROW(parse("A: 00 0 99999999999 0 0 0\n"), RecordingError);
  EXPECT_THROW(parse("E: -1.000000 0003 0000 1\n"), RecordingError);
  EXPECT_THROW(parse("Q: what\n"), RecordingError);
  EXPECT_THROW(parse("B: 01" + std::string(200, ' ') + "\nB: 01 " + [] {
                       std::string s;
                       for (int i = 0; i < 200; ++i) s += "ff ";
                       return s;
                     }() + "\n"),
               RecordingError);
}

TEST(EvemuReader, ReadsTheCommentedHeaderOfAnOldExcerpt) {
  const auto path = test::shared_data(
      "tablet/linuxwacom-wiki-archive/Wacom_Cintiq_24HD_touch_Pen_056a_00f8.evemu.excerpt");
  HEXPEN_REQUIRE_SHARED(path);
  auto rec = read_evemu_file(path);
  EXPECT_EQ(rec.device.name, "Wacom Cintiq 24HD touch Pen");
  EXPECT_EQ(rec.device.product, 0x00f8);
  ASSERT_TRUE(rec.device.has_abs(ABS_X));
  EXPECT_EQ(rec.device.abs.at(ABS_X).maximum, 104280);
  EXPECT_EQ(rec.device.abs.at(ABS_Y).resolution, 200);
  EXPECT_GT(rec.events.size(), 20u);
  EXPECT_TRUE(rec.device.has_key(BTN_TOOL_PEN));  // learnt from its events
}

}  // namespace
}  // namespace hexpen::input
