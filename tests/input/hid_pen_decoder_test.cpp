#include "input/hid_pen_decoder.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "input/hid_recording.hpp"
#include "input/replay_summary.hpp"
#include "tests/input/pen_descriptor.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

using test::pen_report;

constexpr std::uint8_t kTip = 1, kBarrel = 2, kSecondary = 4, kInvert = 8, kEraser = 16, kInRange = 32;

HidPenDecoder decoder(bool with_invert = true, bool with_in_range = true) {
  return HidPenDecoder(parse_hid_descriptor(test::pen_descriptor(with_invert, with_in_range), "pen"));
}

TEST(HidPenDecoder, ConvertsUnitsToMillimetresDegreesAndNormalisedPressure) {
  auto d = decoder();
  ASSERT_TRUE(d.has_pen());
  EXPECT_TRUE(d.has_tilt());
  auto s = d.decode(pen_report(kInRange | kTip, 5000, 4000, 4095, -4500, 2250), 1234);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->time_us, 1234);
  EXPECT_NEAR(s->x_mm, 127.0, 1e-9);   // 5 inches
  EXPECT_NEAR(s->y_mm, 101.6, 1e-9);   // 4 inches
  EXPECT_DOUBLE_EQ(s->pressure, 1.0);
  EXPECT_NEAR(s->tilt_x_deg, -45.0, 1e-9);
  EXPECT_NEAR(s->tilt_y_deg, 22.5, 1e-9);
  EXPECT_TRUE(s->in_proximity);
  EXPECT_TRUE(s->contact);
  EXPECT_EQ(s->tool, Tool::Pen);
  EXPECT_EQ(s->buttons, Button::kTip);
  EXPECT_EQ(d.last_raw_pressure(), 4095);
}

TEST(HidPenDecoder, ReportsProximityOutOnceAndIgnoresOtherReports) {
  auto d = decoder();
  EXPECT_FALSE(d.decode(pen_report(0, 0, 0, 0, 0, 0), 0));  // out of range, never in
  EXPECT_TRUE(d.decode(pen_report(kInRange, 100, 100, 0, 0, 0), 1));
  auto out = d.decode(pen_report(0, 100, 100, 0, 0, 0), 2);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
  EXPECT_FALSE(d.decode(pen_report(0, 100, 100, 0, 0, 0), 3));
  auto other = pen_report(kInRange, 1, 1, 1, 1, 1);
  other[0] = 7;  // a report ID the descriptor does not have
  EXPECT_FALSE(d.decode(other, 4));
  std::vector<std::uint8_t> truncated = {0x01, kInRange, 0x10};
  EXPECT_FALSE(d.decode(truncated, 5));
}

TEST(HidPenDecoder, TellsTheEraserEndByInvert) {
  auto d = decoder();
  auto hover = d.decode(pen_report(kInRange | kInvert, 10, 10, 0, 0, 0), 0);
  ASSERT_TRUE(hover);
  EXPECT_EQ(hover->tool, Tool::Eraser);
  auto rub = d.decode(pen_report(kInRange | kInvert | kEraser, 10, 10, 900, 0, 0), 1);
  EXPECT_EQ(rub->tool, Tool::Eraser);
  EXPECT_TRUE(rub->contact);
}

TEST(HidPenDecoder, QuirkEraserWithoutInvertIsTheSecondBarrelButton) {
  auto d = decoder(/*with_invert=*/false);  // as XP-Pen's Artist descriptors
  auto s = d.decode(pen_report(kInRange | kEraser, 10, 10, 0, 0, 0), 0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->tool, Tool::Pen);
  EXPECT_FALSE(s->contact);
  EXPECT_EQ(s->buttons, Button::kBarrel2);
}

TEST(HidPenDecoder, QuirkContactKeepsThePenInProximityWithoutInRange) {
  auto d = decoder();  // as Goodix GXTP, which drops In Range while in contact
  ASSERT_TRUE(d.decode(pen_report(kInRange, 10, 10, 0, 0, 0), 0));
  auto s = d.decode(pen_report(kTip, 11, 10, 500, 0, 0), 1);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->in_proximity);
  EXPECT_TRUE(s->contact);
}

TEST(HidPenDecoder, ButtonsMapToBarrelFlags) {
  auto d = decoder();
  auto s = d.decode(pen_report(kInRange | kBarrel | kSecondary, 10, 10, 0, 0, 0), 0);
  EXPECT_EQ(s->buttons, Button::kBarrel1 | Button::kBarrel2);
}

TEST(HidPenDecoder, NTrigCaptureDecodesIntoStrokesWithPressure) {
  const auto path = test::shared_data("tablet/bentiss-hid-devices/pen_touch/n-trig_1b96_0c01.hid");
  HEXPEN_REQUIRE_SHARED(path);
  auto r = replay_recording(path, RecordingFormat::Auto, /*keep_samples=*/true);
  EXPECT_EQ(r.format, "hid-recorder");
  ASSERT_EQ(r.devices.size(), 1u);
  const auto& dev = r.devices[0];
  EXPECT_TRUE(dev.decoded);
  EXPECT_EQ(dev.events, 2933u);
  EXPECT_GT(dev.frames, 0u);
  EXPECT_GE(dev.proximity_in, 1u);
  EXPECT_GE(dev.strokes, 1u);
  EXPECT_LE(dev.pressure_frames, dev.frames);
  EXPECT_EQ(dev.strokes, dev.stroke_list.size());
  // Every stroke sample touches and lies on the 256 x 144 mm-class digitizer.
  for (const auto& st : dev.stroke_list)
    for (const auto& s : st.samples) {
      EXPECT_TRUE(s.contact);
      EXPECT_GE(s.x_mm, 0);
      EXPECT_LT(s.x_mm, 400);
    }
}

}  // namespace
}  // namespace hexpen::input
