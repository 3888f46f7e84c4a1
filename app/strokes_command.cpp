// `hexpen strokes classify DATASET.tsv [--json]`: beautifies every stroke of a labelled dataset
// and prints what each became, then how often each primitive came out and, for the classes with
// an expected primitive (data/strokes/expected_primitives.tsv), how many came out as expected.
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "gestures/beautify.hpp"
#include "gestures/expected_primitives.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::app {
namespace {

struct ClassifyOptions {
  std::string dataset;
  bool json = false;
  bool seed_rule = false;
  std::string expected = HEXPEN_DATA_DIR "/strokes/expected_primitives.tsv";
};

struct Tally {
  int correct = 0, total = 0;
  double share() const { return total ? double(correct) / total : 0; }
};

std::string format_residual(double r) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", r);
  return text;
}

void classify(const ClassifyOptions& opt) {
  const auto samples = gestures::read_stroke_dataset_file(opt.dataset);
  const auto expected = opt.expected.empty() ? gestures::ExpectedPrimitives{}
                                             : gestures::ExpectedPrimitives::read_file(opt.expected);
  Tally all, shapes;  // shapes: the line-, circle- and polygon-like classes (not those expected as splines)
  std::map<std::string, Tally> per_class;
  std::map<std::string, int> totals;
  std::map<std::string, std::map<std::string, int>> by_label;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    std::string primitives, residuals;
    std::vector<std::string> kinds;
    for (const auto& stroke : s.strokes) {
      std::string kind;
      double residual = 0;
      if (opt.seed_rule) {
        kind = gestures::primitive_name(gestures::seed_rule_classify(stroke));
      } else {
        auto p = gestures::beautify(stroke);
        kind = gestures::primitive_name(p.kind);
        residual = p.residual;
      }
      ++totals[kind];
      kinds.push_back(kind);
      if (!primitives.empty()) primitives += '+', residuals += '+';
      primitives += kind;
      residuals += format_residual(residual);
    }
    ++by_label[s.label][primitives];
    if (const auto ok = expected.matches(s.label, kinds)) {
      all.correct += *ok, ++all.total;
      per_class[s.label].correct += *ok, ++per_class[s.label].total;
      if (expected.expected(s.label) != "spline") shapes.correct += *ok, ++shapes.total;
    }
    if (opt.json) rows.push_back({{"index", i}, {"label", s.label}, {"primitive", primitives}, {"residual", residuals}});
    else std::cout << i << '\t' << s.label << '\t' << primitives << '\t' << residuals << '\n';
  }
  if (opt.json) {
    nlohmann::json classes = nlohmann::json::object();
    for (const auto& [label, t] : per_class)
      classes[label] = {{"expected", expected.expected(label)}, {"correct", t.correct}, {"samples", t.total},
                        {"accuracy", t.share()}};
    std::cout << nlohmann::json{{"samples", rows},
                                {"totals", totals},
                                {"by_label", by_label},
                                {"expected", {{"correct", all.correct}, {"samples", all.total},
                                              {"accuracy", all.share()}, {"per_class", classes},
                                              {"shapes", {{"correct", shapes.correct}, {"samples", shapes.total},
                                                          {"accuracy", shapes.share()}}}}}}
                     .dump(1)
              << "\n";
    return;
  }
  std::cout << "# " << samples.size() << " samples:";
  for (const auto& [kind, n] : totals) std::cout << ' ' << kind << ' ' << n;
  std::cout << '\n';
  if (all.total == 0) return;
  char text[160];
  std::snprintf(text, sizeof text, "# as expected: %d of %d samples (%.2f %%) in %zu classes\n", all.correct, all.total,
                100 * all.share(), per_class.size());
  std::cout << text;
  std::snprintf(text, sizeof text, "# line, circle and polygon classes: %d of %d (%.2f %%)\n", shapes.correct,
                shapes.total, 100 * shapes.share());
  std::cout << text;
  for (const auto& [label, t] : per_class) {
    std::snprintf(text, sizeof text, "#   %-18s %-12s %3d of %3d (%.1f %%)\n", label.c_str(),
                  expected.expected(label).c_str(), t.correct, t.total, 100 * t.share());
    std::cout << text;
  }
}

}  // namespace

void add_strokes_commands(CLI::App& app) {
  CLI::App* strokes = app.add_subcommand("strokes", "Beautify freehand strokes into lines, arcs, circles...");
  strokes->require_subcommand(1);
  auto opt = std::make_shared<ClassifyOptions>();
  CLI::App* cmd = strokes->add_subcommand("classify", "Classify every stroke of a labelled TSV dataset");
  cmd->add_option("dataset", opt->dataset, "Dataset in the ../shared/data/README.md TSV format")->required();
  cmd->add_flag("--json", opt->json, "Print the rows and totals as JSON");
  cmd->add_option("--expected", opt->expected,
                  "Expected primitive per class (class<TAB>primitive); '' counts nothing")
      ->capture_default_str();
  cmd->add_flag("--seed-rule", opt->seed_rule, "Use the pen-UI paper's end-gap rule instead (for comparison)");
  cmd->callback([opt] { classify(*opt); });
}

}  // namespace hexpen::app
