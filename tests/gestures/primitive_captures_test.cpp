// The project's own labelled strokes: the committed set is what the virtual hand and pen draw,
// and the beautifier gives back the primitive each stroke was drawn as.
#include "tests/gestures/primitive_captures.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "gestures/beautify.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::gestures {
namespace {

const std::string kSet = test::source_path("data/strokes/virtual_pen_primitives.tsv");

TEST(PrimitiveCaptures, TheCommittedSetIsWhatTheVirtualPenDraws) {
  const std::string fresh = test::primitive_captures_tsv();
  if (std::getenv("HEXPEN_REGENERATE_FIXTURES")) {
    std::ofstream(kSet) << fresh;
    GTEST_SKIP() << "rewrote " << kSet;
  }
  EXPECT_TRUE(test::file_text(kSet) == fresh) << kSet << " is stale: rerun with HEXPEN_REGENERATE_FIXTURES=1";
}

TEST(PrimitiveCaptures, EachStrokeBeautifiesIntoThePrimitiveItWasDrawnAs) {
  std::map<std::string, std::pair<int, int>> per_class;  // right, all
  int right = 0, all = 0;
  for (const auto& sample : read_stroke_dataset_file(kSet)) {
    ASSERT_EQ(sample.strokes.size(), 1u) << "line " << sample.line;
    const auto kind = std::string(primitive_name(beautify(sample.strokes[0]).kind));
    auto& [r, n] = per_class[sample.label];
    r += kind == sample.label, ++n;
    right += kind == sample.label, ++all;
    if (kind != sample.label) std::cout << "line " << sample.line << ": " << sample.label << " came out " << kind << "\n";
  }
  EXPECT_EQ(per_class.size(), 6u);
  for (const auto& [label, counts] : per_class) {
    EXPECT_EQ(counts.second, test::kPrimitiveDrawings) << label;
    EXPECT_GE(counts.first, counts.second * 9 / 10) << label;
  }
  EXPECT_GE(right, all * 97 / 100);
}

}  // namespace
}  // namespace hexpen::gestures
