#include "input/pen_source.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "input/evdev_device.hpp"
#include "input/stroke.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

const std::string kFixture = "tests/input/fixtures/pen_two_strokes.evemu";

TEST(PenSource, ARecordingComesAllAtOnceThenEnds) {
  auto src = open_recording_source(test::source_path(kFixture), RecordingFormat::Auto, 0, false);
  std::vector<PenSample> samples;
  EXPECT_EQ(src->read(samples, 0), PenSource::Status::Samples);
  EXPECT_EQ(samples.size(), 7u);
  EXPECT_EQ(src->read(samples, 0), PenSource::Status::Ended);
}

TEST(PenSource, APacedRecordingTakesAsLongAsItWasRecorded) {
  auto src = open_recording_source(test::source_path(kFixture), RecordingFormat::Auto, 0, true);
  std::vector<PenSample> samples;
  const auto start = std::chrono::steady_clock::now();
  while (src->read(samples, 100) != PenSource::Status::Ended) {}
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(samples.size(), 7u);
  EXPECT_GE(ms, 29.0);  // the samples span 30 ms
  for (std::size_t i = 1; i < samples.size(); ++i) EXPECT_GT(samples[i].time_us, samples[i - 1].time_us);
}

// A device unplugged mid-stroke: the source ends, the stroke in progress ends cleanly.
class UnpluggedMidStroke : public PenSource {
 public:
  Status read(std::vector<PenSample>& out, int) override {
    if (calls_++) return Status::Ended;
    PenSample s;
    s.in_proximity = s.contact = true;
    s.tool = Tool::Pen;
    for (int i = 0; i < 5; ++i) out.push_back(s);
    return Status::Samples;
  }
  std::string describe() const override { return "unplugged"; }

 private:
  int calls_ = 0;
};

TEST(PenSource, ADeviceRemovedMidStrokeEndsTheStroke) {
  UnpluggedMidStroke src;
  StrokeBuilder builder;
  std::vector<Stroke> strokes;
  std::vector<PenSample> samples;
  for (;;) {
    samples.clear();
    auto status = src.read(samples, 10);
    for (const auto& s : samples)
      if (auto done = builder.feed(s)) strokes.push_back(*done);
    if (status == PenSource::Status::Ended) {
      if (auto done = builder.finish()) strokes.push_back(*done);
      break;
    }
  }
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_EQ(strokes[0].samples.size(), 5u);
}

TEST(PenSource, NamesTheDeviceItCannotOpen) {
  EXPECT_THROW(open_evdev_source("/dev/input/hexpen-none"), EvdevDeviceError);
  EXPECT_THROW(open_hidraw_source("/dev/hexpen-hidraw-none"), RecordingError);
  EXPECT_THROW(open_recording_source(test::source_path(kFixture), RecordingFormat::Auto, 3, false),
               RecordingError);
  EXPECT_EQ(wacom_tablet_mode_report(), (std::vector<std::uint8_t>{0x02, 0x02}));
}

}  // namespace
}  // namespace hexpen::input
