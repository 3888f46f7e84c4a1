#include "input/evtest_reader.hpp"

#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <sstream>

#include "input/replay_summary.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

const char* kLog = R"(Input driver version is 1.0.1
Input device ID: bus 0x3 vendor 0x56a product 0xb9 version 0x104
Input device name: "Test Pen"
Supported events:
  Event type 1 (EV_KEY)
    Event code 320 (BTN_TOOL_PEN)
    Event code 330 (BTN_TOUCH)
  Event type 3 (EV_ABS)
    Event code 0 (ABS_X)
      Value   8362
      Min        0
      Max    26312
      Resolution     100
    Event code 24 (ABS_PRESSURE)
      Value      0
      Min        0
      Max      255
Testing ... (interrupt to exit)
Event: time 1474204721.005131, type 3 (EV_ABS), code 0 (ABS_X), value 8460
Event: time 1474204721.005131, type 1 (EV_KEY), code 320 (BTN_TOOL_PEN), value 1
Event: time 1474204721.005131, -------------- SYN_REPORT ------------
...
Event: time 1474204721.012095, type 3 (Absolute), code 24 (Pressure), value -3
Event: time 1474204721.012095, -------------- Report Sync ------------
)";

TEST(EvtestReader, ReadsTheHeaderTreeAndEvents) {
  std::istringstream in(kLog);
  auto rec = read_evtest(in, "log.txt");
  EXPECT_EQ(rec.device.name, "Test Pen");
  EXPECT_EQ(rec.device.vendor, 0x56a);
  EXPECT_EQ(rec.device.product, 0xb9);
  EXPECT_TRUE(rec.device.has_key(BTN_TOOL_PEN));
  EXPECT_TRUE(rec.device.has_key(BTN_TOUCH));
  ASSERT_TRUE(rec.device.has_abs(ABS_X));
  EXPECT_EQ(rec.device.abs.at(ABS_X).maximum, 26312);
  EXPECT_EQ(rec.device.abs.at(ABS_X).resolution, 100);
  EXPECT_EQ(rec.device.abs.at(ABS_PRESSURE).maximum, 255);
  ASSERT_EQ(rec.events.size(), 5u);
  EXPECT_EQ(rec.events[0].time_us, 1474204721005131);
  EXPECT_EQ(rec.events[2].type, EV_SYN);
  EXPECT_EQ(rec.events[3].value, -3);
  EXPECT_EQ(rec.events[4].code, SYN_REPORT);  // old evtest's "Report Sync"
}

TEST(EvtestReader, NamesTheLineOfAMalformedEvent) {
  std::istringstream in("Input device name: \"x\"\nEvent: time 1.000001, type 3 (EV_ABS), code 0 (ABS_X)\n");
  try {
    read_evtest(in, "log.txt");
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("log.txt:2:", 0), 0u) << e.what();
  }
}

TEST(EvtestReader, TheSerialWacomLogHasItsEightTouchDowns) {
  const auto path = test::shared_data(
      "tablet/wacom-hid-descriptors/recordings/Lenovo_ThinkPad_X201T__wacom_serial_056a_0090.evtest.txt");
  HEXPEN_REQUIRE_SHARED(path);
  auto r = replay_recording(path, RecordingFormat::Auto, false);
  EXPECT_EQ(r.format, "evtest");
  ASSERT_EQ(r.devices.size(), 1u);
  EXPECT_EQ(r.devices[0].strokes, 8u);  // the README of the data counts 8 pen touch-downs
  EXPECT_GT(r.devices[0].pressure_frames, 0u);
  EXPECT_LE(r.devices[0].max_pressure_raw, 255);
}

}  // namespace
}  // namespace hexpen::input
