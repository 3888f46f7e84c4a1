// Recognition time: the goal is at most 50 us per stroke against 16 classes x 10 templates on one
// core (the $1 set, ../shared/data/gestures/dollar1_unistroke.tsv). Run: build/bench/bench_gestures
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"
#include "gestures/stroke_dataset.hpp"

namespace {

using namespace hexpen::gestures;

void BM_Recognise_Dollar1_16x10(benchmark::State& state) {
  const std::string path = HEXPEN_SHARED_DATA "/gestures/dollar1_unistroke.tsv";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("needs " + path).c_str());
    return;
  }
  const auto samples = read_stroke_dataset_file(path);
  Recogniser recogniser;
  std::map<std::string, int> taken;
  std::vector<const LabelledSample*> tests;
  for (const auto& s : samples) {
    if (s.subject == "1" && taken[s.label] < 10) {
      recogniser.add(s.label, s.strokes);
      ++taken[s.label];
    } else if (s.subject != "1") {
      tests.push_back(&s);
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(recogniser.recognise(tests[i]->strokes));
    i = (i + 1) % tests.size();
  }
  state.counters["templates"] = double(recogniser.size());
}
BENCHMARK(BM_Recognise_Dollar1_16x10)->Unit(benchmark::kMicrosecond);

void BM_Recognise_BuiltIn(benchmark::State& state) {
  const auto templates = read_stroke_dataset_file(HEXPEN_SOURCE_DIR "/data/gestures/templates.tsv");
  const auto recogniser = make_recogniser(templates, read_gesture_bindings_file(HEXPEN_SOURCE_DIR "/data/gestures/bindings.conf"));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(recogniser.recognise(templates[i].strokes));
    i = (i + 1) % templates.size();
  }
  state.counters["templates"] = double(recogniser.size());
}
BENCHMARK(BM_Recognise_BuiltIn)->Unit(benchmark::kMicrosecond);

}  // namespace
