#pragma once
// Labelled gesture datasets in the TSV format of ../shared/data/README.md:
//   class <TAB> subject <TAB> condition <TAB> index <TAB> x,y,t x,y,t ... [ | x,y,t ...]
// Lines starting with '#' are comments.
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

struct LabelledSample {
  std::string label, subject, condition, index;
  MultiStroke strokes;
  int line = 0;  // 1-based line in the source
};

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<LabelledSample> read_stroke_dataset(std::istream& in, const std::string& source_name);
std::vector<LabelledSample> read_stroke_dataset_file(const std::string& path);

}  // namespace hexpen::gestures
