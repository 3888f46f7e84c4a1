#include "gestures/expected_primitives.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "gestures/stroke_dataset.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

ExpectedPrimitives parse(const std::string& text) {
  std::istringstream in(text);
  return ExpectedPrimitives::read(in, "expected.tsv");
}

TEST(ExpectedPrimitives, OnePrimitiveIsWhatEveryStrokeShouldBecome) {
  const auto e = parse("# comment\n\nH\tline\nnull\tcircle+line\n");
  EXPECT_EQ(e.matches("H", {"line", "line", "line"}), true);
  EXPECT_EQ(e.matches("H", {"line", "arc", "line"}), false);
  EXPECT_EQ(e.matches("H", {}), false);
  EXPECT_EQ(e.expected("null"), "circle+line");
}

TEST(ExpectedPrimitives, SeveralPrimitivesAreTheStrokesInAnyOrder) {
  const auto e = parse("null\tcircle+line\n");
  EXPECT_EQ(e.matches("null", {"line", "circle"}), true);
  EXPECT_EQ(e.matches("null", {"circle", "line", "line"}), false);
  EXPECT_EQ(e.matches("star", {"polyline"}), std::nullopt);  // no expectation, not counted
}

TEST(ExpectedPrimitives, ABadRowNamesItsLine) {
  try {
    parse("H\tline\nI\tsquiggle\n");
    FAIL() << "an unknown primitive was accepted";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("expected.tsv:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("squiggle"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("H line\n"), DatasetError);  // no tab
  EXPECT_THROW(parse("H\tline\nH\tarc\n"), DatasetError);  // twice
  EXPECT_THROW(parse("H\t+\n"), DatasetError);
}

TEST(ExpectedPrimitives, TheBundledFileReadsAndCoversLinesCirclesAndPolygons) {
  const auto e = ExpectedPrimitives::read_file(test::source_path("data/strokes/expected_primitives.tsv"));
  EXPECT_EQ(e.expected("circle"), "circle");
  EXPECT_EQ(e.expected("line"), "line");
  EXPECT_EQ(e.expected("rectangle"), "polyline");
  EXPECT_EQ(e.expected("pigtail"), "spline");
}

}  // namespace
}  // namespace hexpen::gestures
