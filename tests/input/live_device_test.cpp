// The live-device path without devices: detection by capability on recorded device
// descriptions, libwacom lookups, and the evemu writer that `hexpen record` uses.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <linux/input-event-codes.h>
#include <unistd.h>

#include <filesystem>

#include "input/device_enumeration.hpp"
#include "input/evdev_device.hpp"
#include "input/evemu_reader.hpp"
#include "input/evemu_writer.hpp"
#include "input/evtest_reader.hpp"
#include "input/libwacom_info.hpp"
#include "input/tablet_detection.hpp"
#include "input/virtual_pen.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

EvdevRecording fixture() {
  return read_evemu_file(test::source_path("tests/input/fixtures/pen_two_strokes.evemu"));
}

TEST(TabletDetection, KnowsAPenByItsAxesAndTools) {
  EXPECT_TRUE(is_pen_tablet(fixture().device));
  EvdevDevice mouse;
  mouse.keys = {BTN_LEFT};
  EXPECT_FALSE(is_pen_tablet(mouse));
  EvdevDevice stylus_only;  // no BTN_TOOL_PEN (a quirk of some serial and I2C pens)
  stylus_only.abs[ABS_X] = {};
  stylus_only.abs[ABS_Y] = {};
  stylus_only.keys = {BTN_STYLUS};
  EXPECT_TRUE(is_pen_tablet(stylus_only));
}

TEST(TabletDetection, TheSerialWacomOfTheEvtestLogIsATablet) {
  const auto path = test::shared_data(
      "tablet/wacom-hid-descriptors/recordings/Lenovo_ThinkPad_X201T__wacom_serial_056a_0090.evtest.txt");
  HEXPEN_REQUIRE_SHARED(path);
  EXPECT_TRUE(is_pen_tablet(read_evtest_file(path).device));
}

TEST(Libwacom, NamesAKnownTabletAndItsStyli) {
  auto info = lookup_libwacom(0x056a, 0x0315);
  ASSERT_TRUE(info) << "libwacom has no Intuos Pro M";
  EXPECT_NE(info->name.find("Intuos Pro"), std::string::npos) << info->name;
  EXPECT_FALSE(info->styli.empty());
  EXPECT_FALSE(lookup_libwacom(0x1234, 0x5678));
}

TEST(EvemuWriter, WritesWhatTheReaderReadsBack) {
  auto rec = fixture();
  const auto path = std::filesystem::temp_directory_path() / ("hexpen_writer_" + std::to_string(::getpid()) + ".evemu");
  {
    EvemuWriter writer(path.string(), rec.device);
    for (const auto& e : rec.events) writer.write(e);
    EXPECT_EQ(writer.frames(), 8u);
  }
  auto back = read_evemu_file(path.string());
  EXPECT_EQ(back.device.name, rec.device.name);
  EXPECT_EQ(back.device.product, rec.device.product);
  EXPECT_EQ(back.device.keys, rec.device.keys);
  ASSERT_EQ(back.device.abs.size(), rec.device.abs.size());
  EXPECT_EQ(back.device.abs.at(ABS_TILT_X).resolution, 57);
  ASSERT_EQ(back.events.size(), rec.events.size());
  for (std::size_t i = 0; i < rec.events.size(); ++i) {
    EXPECT_EQ(back.events[i].time_us, rec.events[i].time_us);
    EXPECT_EQ(back.events[i].value, rec.events[i].value);
  }
  std::filesystem::remove(path);
}

TEST(EvemuWriter, FlushesEachFrameSoACrashLosesAtMostTheLastOne) {
  auto rec = fixture();
  const auto path = std::filesystem::temp_directory_path() / ("hexpen_flush_" + std::to_string(::getpid()) + ".evemu");
  EvemuWriter writer(path.string(), rec.device);
  for (std::size_t i = 0; i < 6; ++i) writer.write(rec.events[i]);  // one whole frame
  writer.write(rec.events[6]);                                      // and part of the next
  // Read while the writer is still open, as after a kill -9.
  auto partial = read_evemu_file(path.string());
  EXPECT_EQ(partial.events.size(), 6u);
  std::filesystem::remove(path);
}

TEST(EvemuWriter, AProcessKilledWhileRecordingLosesAtMostTheFrameInProgress) {
  // The virtual pen's strokes, recorded by a child process that tells after each frame; the
  // parent kills it with SIGKILL after 40 frames, as a crash would.
  std::vector<VirtualPenStroke> strokes(1);
  for (int i = 0; i <= 200; ++i) strokes[0].path.push_back({50 + 0.5 * i, 40 + 0.2 * i});
  const auto rec = draw_with_virtual_pen(strokes);
  const auto path = std::filesystem::temp_directory_path() / ("hexpen_kill_" + std::to_string(::getpid()) + ".evemu");
  int tell[2];
  ASSERT_EQ(pipe(tell), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(tell[0]);
    EvemuWriter writer(path.string(), rec.device);
    for (const auto& e : rec.events) {
      writer.write(e);
      if (e.type == EV_SYN && write(tell[1], "f", 1) != 1) _exit(1);
      if (e.type == EV_SYN) usleep(200);
    }
    pause();
    _exit(0);
  }
  close(tell[1]);
  char c;
  int frames = 0;
  while (frames < 40 && read(tell[0], &c, 1) == 1) ++frames;
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  close(tell[0]);
  const auto kept = read_evemu_file(path.string());
  const auto kept_frames = std::count_if(kept.events.begin(), kept.events.end(), [](auto& e) { return e.type == EV_SYN; });
  EXPECT_GE(kept_frames, 40);  // every frame the recorder had finished is on disk
  std::filesystem::remove(path);
}

TEST(LiveEvdevDevice, NamesTheDeviceItCannotOpen) {
  try {
    LiveEvdevDevice dev("/dev/input/hexpen-no-such-event");
    FAIL();
  } catch (const EvdevDeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/input/hexpen-no-such-event: cannot open"), std::string::npos);
  }
  EXPECT_TRUE(read_hidraw_report_descriptor("/dev/hidraw-none").empty());
}

}  // namespace
}  // namespace hexpen::input
