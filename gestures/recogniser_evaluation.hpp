#pragma once
// The recogniser's accuracy on a labelled dataset.
//  - user-dependent (the $1 paper's test): per subject and speed (the dataset's condition), K
//    random samples of each class are the templates and the other samples are recognised;
//  - user-independent (the $P paper's test): each subject's samples are recognised against K
//    random templates per class drawn only from the other subjects.
// The draw is seeded, so a figure can be reproduced.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gestures/gesture_bindings.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::gestures {

enum class EvaluationProtocol { UserDependent, UserIndependent };

struct EvaluationOptions {
  EvaluationProtocol protocol = EvaluationProtocol::UserDependent;
  int templates_per_class = 1;
  unsigned seed = 1;
  double rotation_tolerance_deg = 30;  // for a class the bindings do not name
  GestureBindings bindings;            // their rotation tolerance for each class they name
  double accept_score = 0.90;
};

struct RecogniserEvaluation {
  std::size_t tested = 0, correct = 0;
  std::size_t correct_but_rejected = 0;  // right class, score under the acceptance score
  std::map<std::string, std::pair<int, int>> per_class;          // label -> correct, tested
  std::map<std::pair<std::string, std::string>, int> confusions;  // (label, taken for) -> count
  std::vector<double> microseconds;                               // one per recognition
  double accuracy() const { return tested ? double(correct) / tested : 0; }
  double false_rejection() const { return correct ? double(correct_but_rejected) / correct : 0; }
  double us_mean() const;
  double us_p95() const;
  // The most frequent confusions, largest first.
  std::vector<std::pair<std::pair<std::string, std::string>, int>> worst_confusions(std::size_t n) const;
};

RecogniserEvaluation evaluate_recogniser(const std::vector<LabelledSample>& samples, const EvaluationOptions& options);

}  // namespace hexpen::gestures
