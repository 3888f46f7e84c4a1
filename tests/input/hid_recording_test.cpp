#include "input/hid_recording.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

HidRecording parse(const std::string& text) {
  std::istringstream in(text);
  return read_hid_recording(in, "rec.hid");
}

TEST(HidRecording, ReadsSeveralDevicesAndTheirReports) {
  auto r = parse(
      "# comment\n"
      "D: 0\nR: 3 05 0d c0\nN: Some Pen\nP: usb-1/input0\nI: 3 056a 0315\n"
      "D: 1\nR: 1 c0\nN: Some Pen Pad\nI: 3 056a 0315\n"
      "D: 1\nE: 0.000001 2 02 01\n"
      "D: 0\nE: 1.5 3 10 20 30\n"
      "   an indented line continues a comment\n");
  ASSERT_EQ(r.devices.size(), 2u);
  EXPECT_EQ(r.devices[0].name, "Some Pen");
  EXPECT_EQ(r.devices[0].vendor, 0x056a);
  EXPECT_EQ(r.devices[0].report_descriptor, (std::vector<std::uint8_t>{0x05, 0x0d, 0xc0}));
  ASSERT_EQ(r.reports.size(), 2u);
  EXPECT_EQ(r.reports[0].device, 1);
  EXPECT_EQ(r.reports[0].time_us, 1);
  EXPECT_EQ(r.reports[1].device, 0);
  EXPECT_EQ(r.reports[1].time_us, 1500000);
  EXPECT_EQ(r.reports[1].bytes, (std::vector<std::uint8_t>{0x10, 0x20, 0x30}));
}

TEST(HidRecording, NamesTheLineOfAMalformedReport) {
  for (const char* bad : {"E: 0.1 3 01 02\n", "E: 0.1 2 01 zz\n", "E: 0.1 1 100\n", "R: x\n",
                          "E: nope 1 00\n", "Q: 1\n", "I: 3 056a\n"}) {
    try {
      parse(std::string("D: 0\n") + bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const RecordingError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("rec.hid:2:", 0), 0u) << e.what();
    }
  }
}

TEST(HidRecording, ReadsEveryRealCapture) {
  const auto dir = test::shared_data("tablet/bentiss-hid-devices");
  HEXPEN_REQUIRE_SHARED(dir);
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".hid") continue;
    ++files;
    auto r = read_hid_recording_file(entry.path().string());
    EXPECT_FALSE(r.devices.empty()) << entry.path();
    EXPECT_FALSE(r.reports.empty()) << entry.path();
    for (const auto& d : r.devices) EXPECT_FALSE(d.report_descriptor.empty()) << entry.path();
  }
  EXPECT_EQ(files, 31);
}

}  // namespace
}  // namespace hexpen::input
