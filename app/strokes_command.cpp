// `hexpen strokes classify DATASET.tsv [--json]`: beautifies every stroke of a labelled dataset
// and prints what each became, then how often each primitive came out.
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "gestures/beautify.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::app {
namespace {

struct ClassifyOptions {
  std::string dataset;
  bool json = false;
  bool seed_rule = false;
};

std::string format_residual(double r) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", r);
  return text;
}

void classify(const ClassifyOptions& opt) {
  const auto samples = gestures::read_stroke_dataset_file(opt.dataset);
  std::map<std::string, int> totals;
  std::map<std::string, std::map<std::string, int>> by_label;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    std::string primitives, residuals;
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
      if (!primitives.empty()) primitives += '+', residuals += '+';
      primitives += kind;
      residuals += format_residual(residual);
    }
    ++by_label[s.label][primitives];
    if (opt.json) rows.push_back({{"index", i}, {"label", s.label}, {"primitive", primitives}, {"residual", residuals}});
    else std::cout << i << '\t' << s.label << '\t' << primitives << '\t' << residuals << '\n';
  }
  if (opt.json) {
    std::cout << nlohmann::json{{"samples", rows}, {"totals", totals}, {"by_label", by_label}}.dump(1) << "\n";
    return;
  }
  std::cout << "# " << samples.size() << " samples:";
  for (const auto& [kind, n] : totals) std::cout << ' ' << kind << ' ' << n;
  std::cout << '\n';
}

}  // namespace

void add_strokes_commands(CLI::App& app) {
  CLI::App* strokes = app.add_subcommand("strokes", "Beautify freehand strokes into lines, arcs, circles...");
  strokes->require_subcommand(1);
  auto opt = std::make_shared<ClassifyOptions>();
  CLI::App* cmd = strokes->add_subcommand("classify", "Classify every stroke of a labelled TSV dataset");
  cmd->add_option("dataset", opt->dataset, "Dataset in the ../shared/data/README.md TSV format")->required();
  cmd->add_flag("--json", opt->json, "Print the rows and totals as JSON");
  cmd->add_flag("--seed-rule", opt->seed_rule, "Use the pen-UI paper's end-gap rule instead (for comparison)");
  cmd->callback([opt] { classify(*opt); });
}

}  // namespace hexpen::app
