// `hexpen gestures eval DATASET.tsv`: the recogniser's accuracy on a labelled dataset
// (gestures/recogniser_evaluation.hpp says how it is measured).
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "gestures/recogniser_evaluation.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::app {
namespace {

struct EvalOptions {
  std::string dataset;
  int per_class = 1;
  double rotation_deg = 30;
  double accept = 0.90;
  bool json = false;
};

void evaluate(const EvalOptions& opt) {
  if (opt.per_class < 1) throw UserError("--per-class must be at least 1");
  const auto samples = gestures::read_stroke_dataset_file(opt.dataset);
  const auto e = gestures::evaluate_recogniser(samples, opt.per_class, opt.rotation_deg, opt.accept);
  const double accuracy = e.accuracy(), false_rejection = e.false_rejection();
  const auto& per_class = e.per_class;
  const std::size_t tested = e.tested;
  if (opt.json) {
    nlohmann::json classes;
    for (const auto& [label, pc] : per_class) classes[label] = pc.second ? double(pc.first) / pc.second : 0;
    std::cout << nlohmann::json{{"dataset", opt.dataset}, {"templates_per_class", opt.per_class},
                                {"tested", tested}, {"accuracy", accuracy},
                                {"false_rejection", false_rejection}, {"per_class", classes}}
                     .dump(2)
              << "\n";
    return;
  }
  for (const auto& [label, pc] : per_class)
    std::cout << label << '\t' << pc.first << '/' << pc.second << '\n';
  std::cout << "# " << tested << " recognised with " << opt.per_class << " template(s) per class and subject: accuracy "
            << accuracy << ", correct but below the acceptance score " << false_rejection << "\n";
}

}  // namespace

void add_gestures_commands(CLI::App& app) {
  CLI::App* gestures = app.add_subcommand("gestures", "Pen gesture recognition");
  gestures->require_subcommand(1);
  auto opt = std::make_shared<EvalOptions>();
  CLI::App* eval = gestures->add_subcommand("eval", "Measure the recogniser on a labelled TSV dataset");
  eval->add_option("dataset", opt->dataset, "Dataset in the ../shared/data/README.md TSV format")->required();
  eval->add_option("--per-class", opt->per_class, "Templates per class and subject")->capture_default_str();
  eval->add_option("--rotation", opt->rotation_deg, "Rotation tolerance in degrees")->capture_default_str();
  eval->add_option("--accept", opt->accept, "Acceptance score (cosine similarity)")->capture_default_str();
  eval->add_flag("--json", opt->json, "Print the figures as JSON");
  eval->callback([opt] { evaluate(*opt); });
}

}  // namespace hexpen::app
