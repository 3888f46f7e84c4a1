#include "gestures/recogniser_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "gestures/recogniser.hpp"

namespace hexpen::gestures {
namespace {

using SampleList = std::vector<const LabelledSample*>;

// K random samples of each class from `pool` (fewer when a class has fewer); the rest returned
// in `rest` when given.
SampleList draw_templates(const SampleList& pool, int k, std::mt19937& rng, SampleList* rest) {
  std::map<std::string, SampleList> by_class;
  for (const auto* s : pool) by_class[s->label].push_back(s);
  SampleList chosen;
  for (auto& [label, list] : by_class) {
    std::shuffle(list.begin(), list.end(), rng);
    const std::size_t n = std::min<std::size_t>(k, list.size());
    chosen.insert(chosen.end(), list.begin(), list.begin() + n);
    if (rest) rest->insert(rest->end(), list.begin() + n, list.end());
  }
  return chosen;
}

void recognise_all(const SampleList& templates, const SampleList& tests, const EvaluationOptions& opt,
                   RecogniserEvaluation& e) {
  Recogniser recogniser(opt.accept_score);
  for (const auto* t : templates)
    recogniser.add(t->label, t->strokes, opt.bindings.rotation_of(t->label, opt.rotation_tolerance_deg));
  for (const auto* s : tests) {
    const auto start = std::chrono::steady_clock::now();
    const auto r = recogniser.recognise(s->strokes);
    e.microseconds.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    ++e.tested;
    auto& pc = e.per_class[s->label];
    ++pc.second;
    if (r.best == s->label) {
      ++e.correct, ++pc.first;
      if (r.name.empty()) ++e.correct_but_rejected;
    } else {
      ++e.confusions[{s->label, r.best}];
    }
  }
}

}  // namespace

double RecogniserEvaluation::us_mean() const {
  return microseconds.empty() ? 0 : std::accumulate(microseconds.begin(), microseconds.end(), 0.0) / microseconds.size();
}

double RecogniserEvaluation::us_p95() const {
  if (microseconds.empty()) return 0;
  auto sorted = microseconds;
  const std::size_t i = std::min(sorted.size() - 1, std::size_t(0.95 * sorted.size()));
  std::nth_element(sorted.begin(), sorted.begin() + i, sorted.end());
  return sorted[i];
}

std::vector<std::pair<std::pair<std::string, std::string>, int>> RecogniserEvaluation::worst_confusions(std::size_t n) const {
  std::vector<std::pair<std::pair<std::string, std::string>, int>> list(confusions.begin(), confusions.end());
  std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (list.size() > n) list.resize(n);
  return list;
}

RecogniserEvaluation evaluate_recogniser(const std::vector<LabelledSample>& samples, const EvaluationOptions& opt) {
  std::map<std::string, SampleList> by_subject, by_subject_and_speed;
  for (const auto& s : samples) {
    by_subject[s.subject].push_back(&s);
    by_subject_and_speed[s.subject + '\t' + s.condition].push_back(&s);
  }
  std::mt19937 rng(opt.seed);
  RecogniserEvaluation e;
  if (opt.protocol == EvaluationProtocol::UserDependent) {
    for (const auto& [subject, own] : by_subject_and_speed) {
      SampleList tests;
      const auto templates = draw_templates(own, opt.templates_per_class, rng, &tests);
      recognise_all(templates, tests, opt, e);
    }
    return e;
  }
  for (const auto& [subject, own] : by_subject) {
    {
      SampleList others;
      for (const auto& [other, list] : by_subject)
        if (other != subject) others.insert(others.end(), list.begin(), list.end());
      recognise_all(draw_templates(others, opt.templates_per_class, rng, nullptr), own, opt, e);
    }
  }
  return e;
}

}  // namespace hexpen::gestures
