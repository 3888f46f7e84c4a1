#include "input/wacom_intuos_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "input/replay_summary.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

using Report = std::vector<std::uint8_t>;

// An enter packet for tool ID 0x802 (Intuos4/5 general pen) with serial 0x12345678.
Report enter_pen() {
  // id = data[2] << 4 | data[3] >> 4 | (data[7] & 0x0f) << 16 | (data[8] & 0xf0) << 8
  // serial = (data[3] & 0x0f) << 28 | data[4] << 20 | data[5] << 12 | data[6] << 4 | data[7] >> 4
  return {0x02, 0xc2, 0x80, 0x21, 0x23, 0x45, 0x67, 0x80, 0x00, 0x00};
}

// A pen packet at 17-bit (x, y) with an 11-bit pressure and tilt (tx, ty) in -64..63.
Report pen_packet(std::uint32_t x, std::uint32_t y, std::uint32_t pressure, int tx, int ty, std::uint8_t buttons) {
  std::uint32_t txu = static_cast<std::uint32_t>(tx + 64), tyu = static_cast<std::uint32_t>(ty + 64);
  Report r(10, 0);
  r[0] = 0x02;
  r[1] = static_cast<std::uint8_t>(0xe0 | buttons | (pressure & 1));  // type 0, ready, in prox
  r[2] = static_cast<std::uint8_t>(x >> 9), r[3] = static_cast<std::uint8_t>(x >> 1);
  r[4] = static_cast<std::uint8_t>(y >> 9), r[5] = static_cast<std::uint8_t>(y >> 1);
  r[6] = static_cast<std::uint8_t>(pressure >> 3);
  r[7] = static_cast<std::uint8_t>(((pressure >> 1) & 3) << 6 | (txu >> 1));
  r[8] = static_cast<std::uint8_t>((txu & 1) << 7 | tyu);
  r[9] = static_cast<std::uint8_t>((x & 1) << 1 | (y & 1));
  return r;
}

const WacomModel& intuos5() { return *find_wacom_model(0x0027); }

TEST(WacomIntuosDecoder, DecodesAPenFromEnterToExit) {
  WacomIntuosDecoder d(intuos5());
  EXPECT_FALSE(d.decode(pen_packet(1000, 1000, 500, 0, 0, 0), 0));  // tool not known yet
  EXPECT_FALSE(d.decode(enter_pen(), 1));
  auto s = d.decode(pen_packet(20001, 10000, 1023, 10, -20, 0x02), 2);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->tool, Tool::Pen);
  EXPECT_EQ(s->serial, 0x12345678u);
  EXPECT_DOUBLE_EQ(s->x_mm, 20001 / 200.0);
  EXPECT_DOUBLE_EQ(s->y_mm, 50.0);
  EXPECT_EQ(d.last_raw_pressure(), 1023);
  EXPECT_NEAR(s->pressure, 1023.0 / 2047.0, 1e-12);
  EXPECT_NEAR(s->tilt_x_deg, 10 * 180 / (57 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(s->tilt_y_deg, -20 * 180 / (57 * std::numbers::pi), 1e-9);
  EXPECT_TRUE(s->contact);
  EXPECT_EQ(s->buttons, kTip | kBarrel1);
  auto hover = d.decode(pen_packet(20001, 10000, 4, 0, 0, 0), 3);
  EXPECT_FALSE(hover->contact);  // at or below the driver's threshold of 10
  auto out = d.decode(Report{0x02, 0x80, 0, 0, 0, 0, 0, 0, 0, 0}, 4);
  ASSERT_TRUE(out);
  EXPECT_FALSE(out->in_proximity);
  EXPECT_FALSE(d.decode(pen_packet(1, 1, 500, 0, 0, 0), 5));  // gone until the next enter
}

TEST(WacomIntuosDecoder, KnowsErasersAndAirbrushesByToolId) {
  EXPECT_EQ(wacom_intuos_tool(0x80a), Tool::Eraser);
  EXPECT_EQ(wacom_intuos_tool(0x902), Tool::Airbrush);
  EXPECT_EQ(wacom_intuos_tool(0x806), Tool::Mouse);
  EXPECT_EQ(wacom_intuos_tool(0x12345), Tool::Pen);  // unknown tools are pens, as in the driver
  EXPECT_EQ(find_wacom_model(0x0013)->protocol, WacomProtocol::Graphire);  // not this one
}

TEST(WacomIntuosDecoder, IgnoresShortAndForeignReports) {
  WacomIntuosDecoder d(intuos5());
  d.decode(enter_pen(), 0);
  EXPECT_FALSE(d.decode(Report{0x02, 0xe0, 0x10}, 1));
  auto pad = pen_packet(100, 100, 100, 0, 0, 0);
  pad[0] = 12;  // the pad's report
  EXPECT_FALSE(d.decode(pad, 2));
}

TEST(WacomIntuosDecoder, RealIntuosAndCintiqCapturesDecodeIntoStrokesWithPressureAndTilt) {
  for (const char* name : {"Wacom_Intuos4_4x6_056a_00B8.hid", "Wacom_Intuos5_touch_M_056a_0027.hid",
                           "Wacom_Intuos_Pro_S_056a_0314.hid", "Wacom_Cintiq_21UX2_056a_00CC.hid",
                           "Wacom_Cintiq_24HD_056a_00F4.hid", "Wacom_DTK2241_056a_0057.hid"}) {
    const auto path = test::shared_data(std::string("tablet/bentiss-hid-devices/tablet/") + name);
    HEXPEN_REQUIRE_SHARED(path);
    auto r = replay_recording(path, RecordingFormat::HidRecorder, true);
    const DeviceReplaySummary* pen = nullptr;
    for (const auto& d : r.devices)
      if (d.frames > 0) pen = &d;
    ASSERT_TRUE(pen) << name;
    EXPECT_GE(pen->proximity_in, 1u) << name;
    EXPECT_GE(pen->strokes, 1u) << name;
    EXPECT_GT(pen->pressure_frames, 0u) << name;
    EXPECT_LE(pen->max_pressure_raw, 2047) << name;
    bool tilted = false;
    for (const auto& st : pen->stroke_list)
      for (const auto& s : st.samples) {
        EXPECT_GE(s.pressure, 0) << name;
        EXPECT_LE(s.pressure, 1) << name;
        EXPECT_LT(std::abs(s.tilt_x_deg), 70) << name;
        tilted |= s.tilt_x_deg != 0 || s.tilt_y_deg != 0;
      }
    EXPECT_TRUE(tilted) << name;
  }
}

}  // namespace
}  // namespace hexpen::input
