#include "input/evdev_pen_decoder.hpp"

#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include <cmath>
#include <numbers>

#include "input/evemu_reader.hpp"
#include "input/replay_summary.hpp"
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

// A pen with 0..1000 pressure and BTN_TOUCH, fed frame by frame.
struct PenDriver {
  EvdevDevice dev = [] {
    EvdevDevice d;
    d.abs[ABS_X] = {0, 10000, 0, 0, 100};
    d.abs[ABS_Y] = {0, 10000, 0, 0, 100};
    d.abs[ABS_PRESSURE] = {0, 1000, 0, 0, 0};
    d.keys = {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOUCH};
    return d;
  }();
  EvdevPenDecoder decoder{dev};
  std::int64_t t = 0;

  std::optional<PenSample> frame(std::initializer_list<EvdevEvent> events) {
    t += 5000;
    for (auto e : events) {
      e.time_us = t;
      decoder.feed(e);
    }
    return decoder.feed({t, EV_SYN, SYN_REPORT, 0});
  }
};

TEST(EvdevPenDecoder, QuirkContactFromPressureHasHysteresisAndIgnoresBtnTouch) {
  PenDriver pen;
  pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}});
  // BTN_TOUCH early, pressure still 1 %: not yet in contact.
  EXPECT_FALSE(pen.frame({{0, EV_KEY, BTN_TOUCH, 1}, {0, EV_ABS, ABS_PRESSURE, 10}})->contact);
  EXPECT_TRUE(pen.frame({{0, EV_ABS, ABS_PRESSURE, 30}})->contact);   // above 2 %
  EXPECT_TRUE(pen.frame({{0, EV_ABS, ABS_PRESSURE, 15}})->contact);   // between: stays down
  EXPECT_FALSE(pen.frame({{0, EV_ABS, ABS_PRESSURE, 5}})->contact);   // below 1 %: up
  EXPECT_FALSE(pen.frame({{0, EV_ABS, ABS_PRESSURE, 15}})->contact);  // between: stays up
}

TEST(EvdevPenDecoder, QuirkWornPenOffsetBecomesThePensZero) {
  PenDriver pen;
  // A worn pen rests at 80 (8 %): that is its zero, not a touch.
  auto in = pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}, {0, EV_ABS, ABS_PRESSURE, 80}});
  EXPECT_DOUBLE_EQ(in->pressure, 0);
  EXPECT_FALSE(in->contact);
  auto press = pen.frame({{0, EV_ABS, ABS_PRESSURE, 540}});
  EXPECT_NEAR(press->pressure, 460.0 / 920.0, 1e-12);
  EXPECT_TRUE(press->contact);
  // A resting pressure above 20 % of the range is a press, not wear.
  PenDriver pressed;
  auto hard = pressed.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}, {0, EV_ABS, ABS_PRESSURE, 500}});
  EXPECT_DOUBLE_EQ(hard->pressure, 0.5);
}

TEST(EvdevPenDecoder, QuirkMissingProximityOutEndsProximityAfterATimeout) {
  PenDriver pen;
  pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}, {0, EV_ABS, ABS_PRESSURE, 500}});
  EXPECT_FALSE(pen.decoder.expire(pen.t + 10000));
  auto out = pen.decoder.expire(pen.t + 60000);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
  EXPECT_FALSE(pen.decoder.expire(pen.t + 90000));  // once
  pen.t += 60000;
  auto back = pen.frame({{0, EV_ABS, ABS_X, 5}});  // events again: back in proximity
  EXPECT_TRUE(back->in_proximity);
  // A device that releases its tool key itself never times out.
  pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 0}});
  pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}});
  EXPECT_FALSE(pen.decoder.expire(pen.t + 1000000));
}

TEST(EvdevPenDecoder, QuirkPenAndEraserTogetherIsTheEraser) {
  PenDriver pen;
  auto s = pen.frame({{0, EV_KEY, BTN_TOOL_PEN, 1}, {0, EV_KEY, BTN_TOOL_RUBBER, 1}});
  EXPECT_EQ(s->tool, Tool::Eraser);
}

TEST(EvdevPenDecoder, QuirkMissingToolPenFakesAPenWhileFramesArrive) {
  EvdevDevice dev;
  dev.abs[ABS_X] = {0, 1000, 0, 0, 10};
  dev.abs[ABS_Y] = {0, 1000, 0, 0, 10};
  dev.keys = {BTN_TOUCH, BTN_STYLUS};  // no BTN_TOOL_* at all
  EvdevPenDecoder d(dev);
  d.feed({0, EV_ABS, ABS_X, 100});
  d.feed({0, EV_KEY, BTN_TOUCH, 1});
  auto s = d.feed({0, EV_SYN, SYN_REPORT, 0});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->in_proximity);
  EXPECT_EQ(s->tool, Tool::Pen);
  EXPECT_TRUE(s->contact);
  auto out = d.expire(100000);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
}

TEST(EvdevPenDecoder, QuirkSignedSerialIsReadUnsigned) {
  const auto path = test::shared_data("tablet/linuxwacom-wiki-archive/Wacom_Intuos4_6x9_056a_00b9.evtest.excerpt");
  HEXPEN_REQUIRE_SHARED(path);
  auto r = replay_recording(path, RecordingFormat::Evtest, true);
  ASSERT_FALSE(r.devices[0].samples.empty());
  // The 2010 kernel printed the eraser's serial as -1719661676.
  EXPECT_EQ(r.devices[0].samples[0].serial, 2575305620u);
  EXPECT_EQ(r.devices[0].samples[0].tool, Tool::Eraser);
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
