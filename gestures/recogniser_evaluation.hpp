#pragma once
// The recogniser's accuracy on a labelled dataset, measured as the $1 paper does
// (user-dependent): per subject, the first K samples of each class are the templates and the
// subject's other samples are recognised.
#include <map>
#include <string>
#include <vector>

#include "gestures/stroke_dataset.hpp"

namespace hexpen::gestures {

struct RecogniserEvaluation {
  std::size_t tested = 0, correct = 0;
  std::size_t correct_but_rejected = 0;  // right class, score under the acceptance score
  std::map<std::string, std::pair<int, int>> per_class;  // label -> correct, tested
  double accuracy() const { return tested ? double(correct) / tested : 0; }
  double false_rejection() const { return correct ? double(correct_but_rejected) / correct : 0; }
};

RecogniserEvaluation evaluate_recogniser(const std::vector<LabelledSample>& samples, int templates_per_class,
                                         double rotation_tolerance_deg = 30, double accept_score = 0.90);

}  // namespace hexpen::gestures
