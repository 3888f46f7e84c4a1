#include "input/evdev_pen_decoder.hpp"

#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <cmath>
#include <numbers>

#include "input/evemu_reader.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

std::vector<PenSample> decode(const EvdevRecording& rec) {
  EvdevPenDecoder decoder(rec.device);
  std::vector<PenSample> out;
  for (const auto& ev : rec.events)
    if (auto s = decoder.feed(ev)) out.push_back(*s);
  return out;
}

EvdevRecording fixture() {
  return read_evemu_file(test::source_path("tests/input/fixtures/pen_two_strokes.evemu"));
}

TEST(EvdevPenDecoder, EmitsOneSamplePerFrameWhileInProximity) {
  auto samples = decode(fixture());
  // 6 frames in proximity, then the proximity-out frame; the hover after it is not reported.
  ASSERT_EQ(samples.size(), 7u);
  EXPECT_TRUE(samples.front().in_proximity);
  EXPECT_EQ(samples.front().tool, Tool::Pen);
  EXPECT_EQ(samples.front().serial, 12345u);
  EXPECT_FALSE(samples.back().in_proximity);
  EXPECT_EQ(samples.back().time_us, 30000);
}

TEST(EvdevPenDecoder, ConvertsUnitsToMillimetresNormalisedPressureAndDegrees) {
  auto samples = decode(fixture());
  EXPECT_DOUBLE_EQ(samples[0].x_mm, 50.0);   // 10000 units at 200 units/mm
  EXPECT_DOUBLE_EQ(samples[0].y_mm, 25.0);
  EXPECT_DOUBLE_EQ(samples[0].distance, 30);
  EXPECT_NEAR(samples[1].pressure, 4000.0 / 8191.0, 1e-12);
  EXPECT_DOUBLE_EQ(samples[2].pressure, 1.0);
  // 57 units at 57 units per radian is one radian.
  EXPECT_NEAR(samples[1].tilt_x_deg, 180.0 / std::numbers::pi, 1e-9);
}

TEST(EvdevPenDecoder, KeepsAxesThatDidNotChangeInAFrame) {
  auto samples = decode(fixture());
  // Frame 3 sends only pressure and BTN_TOUCH: x stays at the previous frame's value.
  EXPECT_DOUBLE_EQ(samples[3].x_mm, 51.0);
  EXPECT_NEAR(samples[3].tilt_x_deg, 180.0 / std::numbers::pi, 1e-9);
}

TEST(EvdevPenDecoder, ReportsContactAndBarrelButtons) {
  auto samples = decode(fixture());
  std::vector<bool> contact;
  for (const auto& s : samples) contact.push_back(s.contact);
  EXPECT_EQ(contact, (std::vector<bool>{false, true, true, false, true, false, false}));
  EXPECT_EQ(samples[2].buttons, kTip | kBarrel1);
  EXPECT_EQ(samples[3].buttons, 0u);
}

TEST(EvdevPenDecoder, DiscardsAFrameCutBySynDropped) {
  auto rec = fixture();
  // Drop the events of the second frame (x -> 10100, pressure 4000, touch down).
  std::vector<EvdevEvent> events(rec.events.begin(), rec.events.begin() + 6);
  events.push_back({5000, EV_SYN, SYN_DROPPED, 0});
  events.insert(events.end(), rec.events.begin() + 6, rec.events.end());
  rec.events = events;
  auto samples = decode(rec);
  ASSERT_EQ(samples.size(), 6u);
  EXPECT_DOUBLE_EQ(samples[1].x_mm, 51.0);  // the next complete frame
}

TEST(EvdevPenDecoder, TakesContactFromPressureWithoutBtnTouch) {
  EvdevDevice dev;
  dev.abs[ABS_X] = {0, 1000, 0, 0, 10};
  dev.abs[ABS_Y] = {0, 1000, 0, 0, 10};
  dev.abs[ABS_PRESSURE] = {0, 255, 0, 0, 0};
  dev.keys = {BTN_TOOL_PEN};
  EvdevPenDecoder decoder(dev);
  decoder.feed({0, EV_KEY, BTN_TOOL_PEN, 1});
  decoder.feed({0, EV_ABS, ABS_PRESSURE, 100});
  auto s = decoder.feed({0, EV_SYN, SYN_REPORT, 0});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->contact);
  EXPECT_EQ(s->buttons, kTip);
}

TEST(EvdevPenDecoder, DecodesTheCintiqExcerptAsAHoveringPen) {
  const auto path = test::shared_data(
      "tablet/linuxwacom-wiki-archive/Wacom_Cintiq_24HD_touch_Pen_056a_00f8.evemu.excerpt");
  HEXPEN_REQUIRE_SHARED(path);
  auto samples = decode(read_evemu_file(path));
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples[0].tool, Tool::Pen);
  EXPECT_EQ(samples[0].serial, 914359898u);
  EXPECT_NEAR(samples[0].x_mm, (85450 - 200) / 200.0, 1e-9);
  EXPECT_NEAR(samples[1].tilt_x_deg, 71, 1e-9);  // no resolution: degrees already
}

}  // namespace
}  // namespace hexpen::input
