#include "gestures/stroke_dataset.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

std::vector<LabelledSample> parse(const std::string& text) {
  std::istringstream in(text);
  return read_stroke_dataset(in, "set.tsv");
}

TEST(StrokeDataset, ReadsUniAndMultistrokeSamples) {
  auto s = parse("# comment\nline\t1\tslow\t0\t0,0,0 10,0,5\nx\t2\tfast\t3\t0,0,0 1,1,1 | 1,0,2 0,1,3\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].label, "line");
  EXPECT_EQ(s[0].line, 2);
  ASSERT_EQ(s[0].strokes.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].strokes[0][1].x, 10);
  EXPECT_DOUBLE_EQ(s[0].strokes[0][1].t_ms, 5);
  ASSERT_EQ(s[1].strokes.size(), 2u);
  EXPECT_DOUBLE_EQ(s[1].strokes[1][0].t_ms, 2);
}

TEST(StrokeDataset, NamesTheLineAtFault) {
  for (const char* bad : {"a\tb\tc\t0\t1,2,3 x,4,5\n", "a\tb\tc\n", "a\tb\tc\t0\t1,1,1 |\n",
                          "\tb\tc\t0\t1,1,1\n", "a\tb\tc\t0\t| 1,1,1\n"}) {
    try {
      parse(std::string("# header\n") + bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const DatasetError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("set.tsv:2:", 0), 0u) << e.what();
    }
  }
}

TEST(StrokeDataset, ReadsTheDollarOneSetWholly) {
  const auto path = test::shared_data("gestures/dollar1_unistroke.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  auto samples = read_stroke_dataset_file(path);
  EXPECT_EQ(samples.size(), 5280u);
  std::map<std::string, int> per_class;
  for (const auto& s : samples) {
    ++per_class[s.label];
    EXPECT_EQ(s.strokes.size(), 1u);
  }
  EXPECT_EQ(per_class.size(), 16u);
  EXPECT_EQ(per_class["pigtail"], 330);
}

TEST(StrokeDataset, ReadsTheMmgMultistrokeSet) {
  const auto path = test::shared_data("gestures/mmg_pen.tsv");
  HEXPEN_REQUIRE_SHARED(path);
  auto samples = read_stroke_dataset_file(path);
  EXPECT_EQ(samples.size(), 4807u);
  std::size_t most = 0;
  for (const auto& s : samples) most = std::max(most, s.strokes.size());
  EXPECT_GE(most, 2u);
  EXPECT_LE(most, 6u);
}

}  // namespace
}  // namespace hexpen::gestures
