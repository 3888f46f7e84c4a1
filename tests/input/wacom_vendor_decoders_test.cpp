// The Wacom vendor protocols other than Intuos, on hand-made reports, and every real capture of
// ../shared/data/tablet decoded into strokes with pressure by whichever decoder its device needs.
#include <gtest/gtest.h>

#include "input/pen_report_decoder.hpp"
#include "input/replay_summary.hpp"
#include "input/wacom_bpt_decoder.hpp"
#include "input/wacom_dtu_decoder.hpp"
#include "input/wacom_graphire_decoder.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

using Report = std::vector<std::uint8_t>;

TEST(WacomGraphireDecoder, DecodesPenEraserAndProximityOut) {
  WacomGraphireDecoder d(*find_wacom_model(0x0013));
  EXPECT_FALSE(d.decode(Report{2, 0x00, 0, 0, 0, 0, 0, 0}, 0));  // out, never in
  // In proximity, pen, tip and barrel 1; X 800, Y 400, pressure 0x1ff.
  auto s = d.decode(Report{2, 0x83, 0x20, 0x03, 0x90, 0x01, 0xff, 0x01}, 1);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->tool, Tool::Pen);
  EXPECT_DOUBLE_EQ(s->x_mm, 800 / 80.0);
  EXPECT_DOUBLE_EQ(s->y_mm, 400 / 80.0);
  EXPECT_EQ(d.last_raw_pressure(), 511);
  EXPECT_DOUBLE_EQ(s->pressure, 1.0);
  EXPECT_EQ(s->buttons, kTip | kBarrel1);
  auto out = d.decode(Report{2, 0x00, 0, 0, 0, 0, 0, 0}, 2);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
  auto eraser = d.decode(Report{2, 0xa0, 0x10, 0, 0x10, 0, 0, 0}, 3);
  EXPECT_EQ(eraser->tool, Tool::Eraser);
}

TEST(WacomBptDecoder, WaitsForAPositionAndHoldsItWhileNotInProximity) {
  WacomBptDecoder d(*find_wacom_model(0x0302));
  EXPECT_FALSE(d.decode(Report{2, 0x80, 0, 0, 0, 0, 0, 0, 16}, 0));  // in range, no position yet
  auto hover = d.decode(Report{2, 0xc0, 0xe8, 0x03, 0xf4, 0x01, 0, 0, 10}, 1);
  ASSERT_TRUE(hover);
  EXPECT_DOUBLE_EQ(hover->x_mm, 10.0);
  EXPECT_DOUBLE_EQ(hover->y_mm, 5.0);
  EXPECT_DOUBLE_EQ(hover->distance, 6);
  EXPECT_FALSE(hover->contact);
  auto touch = d.decode(Report{2, 0xe1, 0xe8, 0x03, 0xf4, 0x01, 0x00, 0x02, 20}, 2);
  EXPECT_TRUE(touch->contact);
  EXPECT_EQ(d.last_raw_pressure(), 512);
  auto high = d.decode(Report{2, 0x80, 0, 0, 0, 0, 0, 0, 16}, 3);  // in range, position stale
  EXPECT_DOUBLE_EQ(high->x_mm, 10.0);
  auto out = d.decode(Report{2, 0x00, 0, 0, 0, 0, 0, 0, 0}, 4);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
}

TEST(WacomDtuDecoder, ReadsBothDtuLayouts) {
  WacomDtuDecoder dtu(*find_wacom_model(0x00CE));
  auto s = dtu.decode(Report{2, 0x21, 0x64, 0x00, 0xc8, 0x00, 0x00, 0x01}, 0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->x_mm, 1.0);
  EXPECT_EQ(dtu.last_raw_pressure(), 256);
  EXPECT_TRUE(s->contact);
  WacomDtuDecoder dtus(*find_wacom_model(0x00FB));
  auto t = dtus.decode(Report{17, 0x90 | 0x01, 0x20, 0x00, 0x64, 0x00, 0xc8, 0x00}, 0);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->tool, Tool::Pen);
  EXPECT_DOUBLE_EQ(t->x_mm, 1.0);
  EXPECT_DOUBLE_EQ(t->y_mm, 2.0);
  EXPECT_EQ(dtus.last_raw_pressure(), 0x120);
  EXPECT_TRUE(t->contact);
}

TEST(PenReportDecoder, PicksTheDecoderTheDeviceNeeds) {
  const std::vector<std::uint8_t> vendor_blob = {0x06, 0x00, 0xff, 0x09, 0x01, 0xa1, 0x01, 0xc0};
  EXPECT_STREQ(make_pen_report_decoder(0x056a, 0x0027, vendor_blob, "x")->protocol(), "wacom-intuos");
  EXPECT_STREQ(make_pen_report_decoder(0x056a, 0x0303, vendor_blob, "x")->protocol(), "wacom-bpt");
  EXPECT_EQ(make_pen_report_decoder(0x056a, 0x0001, vendor_blob, "x"), nullptr);
  EXPECT_EQ(make_pen_report_decoder(0x1234, 0x0027, vendor_blob, "x"), nullptr);
}

class RealCapture : public ::testing::TestWithParam<const char*> {};

TEST_P(RealCapture, DecodesIntoStrokesWithPressure) {
  const auto path = test::shared_data(GetParam());
  HEXPEN_REQUIRE_SHARED(path);
  auto r = replay_recording(path, RecordingFormat::HidRecorder, false);
  std::uint64_t strokes = 0, pressure_frames = 0, proximity_in = 0;
  for (const auto& d : r.devices) {
    strokes += d.strokes;
    pressure_frames += d.pressure_frames;
    proximity_in += d.proximity_in;
    EXPECT_LE(d.pressure_frames, d.frames);
  }
  EXPECT_GE(proximity_in, 1u);
  EXPECT_GE(strokes, 1u);
  EXPECT_GT(pressure_frames, 0u);
}

// The captures with pen strokes (../shared/data/README.md: all but Bamboo 2FG, touch only;
// Intuos2 4x5, left in boot-mouse mode; Intuos3 6x8, a mouse only).
INSTANTIATE_TEST_SUITE_P(
    Tablets, RealCapture,
    ::testing::Values(
        "tablet/bentiss-hid-devices/tablet/WACOM_Pen_Tablet_056a_0081.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_BambooFun_4x5_056a_0017.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Bamboo_056a_0065.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Bamboo_Pen_056a_00D4.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_12WX_056a_00C6.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_21UX2_056a_00CC.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_21UX_056a_003F.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_22HDT_056a_005E+005B.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_22HD_056a_00FA.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Cintiq_24HD_056a_00F4.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_DTK2241_056a_0057.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_DTU1031_056a_00FB.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_DTU2231_056a_00CE.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Graphire3_056a_0013.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos3_9x12_056a_00B2.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos4_4x6_056a_00B8.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos4_WL_056a_00BC.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos5_touch_L_056a_0028.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos5_touch_M_056a_0027.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos5_touch_S_056a_0026.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_M_056a_0323.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_PT_M_056a_0303.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_PT_S_056a_0302.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_Pro_M_056a_0315.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_Pro_S_056a_0314.hid",
        "tablet/bentiss-hid-devices/tablet/Wacom_Intuos_S_056a_030E.hid",
        "tablet/bentiss-hid-devices/pen_touch/n-trig_1b96_0c01.hid",
        "tablet/bentiss-hid-devices/pen_touch/n-trig_1b96_1000.hid",
        "tablet/wacom-hid-descriptors/recordings/Wacom_PenPartner_056a_0061.hid"),
    [](const auto& info) {
      std::string name = std::string(info.param).substr(std::string(info.param).rfind('/') + 1);
      for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

}  // namespace
}  // namespace hexpen::input
