#pragma once
// What primitive each class of a labelled dataset should beautify into, so that the beautifier's
// accuracy can be counted (data/strokes/expected_primitives.tsv). One class a line:
//   class <TAB> primitive              every stroke of a sample should become it
//   class <TAB> primitive+primitive    the sample's strokes, in any order
// Lines starting with '#' and blank lines are comments.
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hexpen::gestures {

class ExpectedPrimitives {
 public:
  // Throws DatasetError naming the source and line of a malformed row or unknown primitive.
  static ExpectedPrimitives read(std::istream& in, const std::string& source_name);
  static ExpectedPrimitives read_file(const std::string& path);

  // Whether the primitives a sample's strokes became are what its class should give; nullopt
  // when the class has no expectation.
  std::optional<bool> matches(const std::string& label, const std::vector<std::string>& primitives) const;
  // The expectation as written ("polyline", "circle+line"); empty when there is none.
  std::string expected(const std::string& label) const;

 private:
  struct Expectation {
    std::vector<std::string> primitives;  // sorted; one entry: every stroke
    std::string text;
  };
  std::map<std::string, Expectation> by_class_;
};

}  // namespace hexpen::gestures
