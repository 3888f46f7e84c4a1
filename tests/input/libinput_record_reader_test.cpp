#include "input/libinput_record_reader.hpp"

#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <sstream>

#include "input/replay_summary.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

const std::string kFixture = "tests/input/fixtures/pen.libinput-record.yml";

TEST(LibinputRecordReader, ReadsTheDeviceAndItsEvents) {
  auto recs = read_libinput_record_file(test::source_path(kFixture));
  ASSERT_EQ(recs.size(), 1u);
  const auto& r = recs[0];
  EXPECT_EQ(r.device.name, "hexpen virtual pen");
  EXPECT_EQ(r.device.vendor, 1386);
  EXPECT_TRUE(r.device.has_key(BTN_TOOL_PEN));
  EXPECT_TRUE(r.device.has_key(BTN_STYLUS));
  EXPECT_EQ(r.device.abs.at(ABS_X).resolution, 200);
  EXPECT_EQ(r.device.abs.at(ABS_TILT_X).minimum, -64);
  ASSERT_EQ(r.events.size(), 15u);
  EXPECT_EQ(r.events[4].time_us, 5000);
  EXPECT_EQ(r.events[4].code, ABS_PRESSURE);
  EXPECT_EQ(r.events[4].value, 4000);
}

TEST(LibinputRecordReader, ReplaysIntoOneStroke) {
  auto r = replay_recording(test::source_path(kFixture), RecordingFormat::Auto, false);
  EXPECT_EQ(r.format, "libinput-record");
  ASSERT_EQ(r.devices.size(), 1u);
  EXPECT_EQ(r.devices[0].proximity_in, 1u);
  EXPECT_EQ(r.devices[0].strokes, 1u);
  EXPECT_EQ(r.devices[0].pressure_frames, 2u);
  EXPECT_EQ(r.devices[0].max_pressure_raw, 6000);
}

TEST(LibinputRecordReader, NamesTheLineOfABadEvent) {
  std::istringstream in("devices:\n- node: /dev/input/event1\n  evdev:\n    name: \"x\"\n  events:\n"
                        "  - evdev:\n    - [0, 0, 3, 0]\n");
  try {
    read_libinput_record(in, "rec.yml");
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("rec.yml:7:", 0), 0u) << e.what();
  }
  std::istringstream empty("version: 1\n");
  EXPECT_THROW(read_libinput_record(empty, "rec.yml"), RecordingError);
}

TEST(LibinputRecordReader, ReadsAMegabyteLongLineWithoutRunningOutOfStack) {
  // std::regex matched these lines once and recursed per character (fuzz_libinput_record).
  std::string keys;
  for (int i = 0; i < 200000; ++i) keys += "320, ";
  std::istringstream in("devices:\n- node: /dev/input/event1\n  evdev:\n    name: \"x\"\n    codes:\n      1: [" + keys +
                        "331]\n    absinfo:\n      0: [0, 44704, 4, 0, " + std::string(1000000, ' ') + "200]\n");
  const auto recs = read_libinput_record(in, "long.yml");
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_TRUE(recs[0].device.has_key(BTN_TOOL_PEN));
  EXPECT_TRUE(recs[0].device.has_key(BTN_STYLUS));
  EXPECT_EQ(recs[0].device.abs.at(ABS_X).resolution, 200);
}

}  // namespace
}  // namespace hexpen::input
