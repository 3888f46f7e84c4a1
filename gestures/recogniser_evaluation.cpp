#include "gestures/recogniser_evaluation.hpp"

#include "gestures/recogniser.hpp"

namespace hexpen::gestures {

RecogniserEvaluation evaluate_recogniser(const std::vector<LabelledSample>& samples, int per_class,
                                         double rotation_deg, double accept) {
  std::map<std::string, std::vector<const LabelledSample*>> by_subject;
  for (const auto& s : samples) by_subject[s.subject].push_back(&s);
  RecogniserEvaluation e;
  for (const auto& [subject, list] : by_subject) {
    Recogniser recogniser(accept);
    std::map<std::string, int> taken;
    std::vector<const LabelledSample*> tests;
    for (const auto* s : list) {
      if (taken[s->label] < per_class) {
        recogniser.add(s->label, s->strokes, rotation_deg);
        ++taken[s->label];
      } else {
        tests.push_back(s);
      }
    }
    for (const auto* s : tests) {
      auto r = recogniser.recognise(s->strokes);
      ++e.tested;
      auto& pc = e.per_class[s->label];
      ++pc.second;
      if (r.best == s->label) {
        ++e.correct, ++pc.first;
        if (r.name.empty()) ++e.correct_but_rejected;
      }
    }
  }
  return e;
}

}  // namespace hexpen::gestures
