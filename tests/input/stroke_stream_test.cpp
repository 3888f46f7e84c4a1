#include "input/stroke_stream.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/shared_data.hpp"

namespace hexpen::input {
namespace {

// A source that gives a pen stroke's samples and then fails as an unplugged tablet does.
class UnpluggedMidStroke : public PenSource {
 public:
  explicit UnpluggedMidStroke(bool throws) : throws_(throws) {}
  Status read(std::vector<PenSample>& out, int) override {
    if (sent_ == 10) {
      if (throws_) throw std::runtime_error("No such device");
      return Status::Ended;
    }
    PenSample s;
    s.time_us = sent_ * 5000;
    s.x_mm = sent_;
    s.in_proximity = true;
    s.tool = Tool::Pen;
    s.contact = sent_ >= 2;  // down from the third sample on, and never lifted
    s.pressure = s.contact ? 0.5 : 0;
    out.push_back(s);
    ++sent_;
    return Status::Samples;
  }
  std::string describe() const override { return "/dev/input/event99"; }

 private:
  bool throws_;
  int sent_ = 0;
};

TEST(StrokeStream, AReadErrorMidStrokeEndsTheStrokeCleanlyAndNamesTheDevice) {
  UnpluggedMidStroke source(true);
  std::vector<Stroke> strokes;
  const auto end = read_strokes(source, [&](Stroke&& s) { strokes.push_back(std::move(s)); });
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_EQ(strokes[0].samples.size(), 8u);
  EXPECT_TRUE(end.cut_mid_stroke);
  EXPECT_EQ(end.error, "/dev/input/event99: No such device");
  EXPECT_EQ(end.samples, 10u);
}

TEST(StrokeStream, ASourceThatEndsMidStrokeEndsTheStrokeToo) {
  UnpluggedMidStroke source(false);
  int strokes = 0;
  const auto end = read_strokes(source, [&](Stroke&&) { ++strokes; });
  EXPECT_EQ(strokes, 1);
  EXPECT_TRUE(end.cut_mid_stroke);
  EXPECT_TRUE(end.error.empty());
}

TEST(StrokeStream, ReadsARecordingsStrokes) {
  auto source = open_recording_source(test::source_path("tests/input/fixtures/pen_two_strokes.evemu"),
                                      RecordingFormat::Auto, 0, false);
  int strokes = 0;
  const auto end = read_strokes(*source, [&](Stroke&&) { ++strokes; });
  EXPECT_EQ(strokes, 2);
  EXPECT_FALSE(end.cut_mid_stroke);
}

}  // namespace
}  // namespace hexpen::input
