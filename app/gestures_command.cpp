// `hexpen gestures eval DATASET.tsv`: the recogniser's accuracy on a labelled dataset
// (gestures/recogniser_evaluation.hpp says how it is measured).
// `hexpen gestures recognise CAPTURE`: each gesture in a pen capture, and what it would do.
// `hexpen gestures add NAME CAPTURE`: the capture's strokes become a template of the user's.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/pen_strokes.hpp"
#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser_evaluation.hpp"
#include "gestures/stroke_dataset.hpp"
#include "gestures/stroke_role.hpp"
#include "input/replay_summary.hpp"

namespace hexpen::app {
namespace {

struct EvalOptions {
  std::string dataset;
  std::string protocol = "user-dependent";
  gestures::EvaluationOptions evaluation;
  GestureFiles files;  // the bindings give each bound class its rotation tolerance
  bool json = false;
};

void evaluate(EvalOptions opt) {
  auto& ev = opt.evaluation;
  if (ev.templates_per_class < 1) throw UserError("--templates-per-class must be at least 1");
  ev.protocol = opt.protocol == "user-independent" ? gestures::EvaluationProtocol::UserIndependent
                                                   : gestures::EvaluationProtocol::UserDependent;
  const auto samples = gestures::read_stroke_dataset_file(opt.dataset);
  ev.bindings = opt.files.bindings();
  const auto e = gestures::evaluate_recogniser(samples, ev);
  const auto confused = e.worst_confusions(10);
  if (opt.json) {
    nlohmann::json classes = nlohmann::json::object(), confusions = nlohmann::json::array();
    for (const auto& [label, pc] : e.per_class) classes[label] = pc.second ? double(pc.first) / pc.second : 0;
    for (const auto& [pair, n] : confused) confusions.push_back({{"label", pair.first}, {"taken_for", pair.second}, {"count", n}});
    std::cout << nlohmann::json{{"dataset", opt.dataset},
                                {"protocol", opt.protocol},
                                {"templates_per_class", ev.templates_per_class},
                                {"seed", ev.seed},
                                {"bindings", opt.files.bindings_path()},
                                {"samples", e.tested},
                                {"accuracy", e.accuracy()},
                                {"false_rejection", e.false_rejection()},
                                {"per_class", classes},
                                {"confusions", confusions},
                                {"us_mean", e.us_mean()},
                                {"us_p95", e.us_p95()}}
                     .dump(2)
              << "\n";
    return;
  }
  for (const auto& [label, pc] : e.per_class)
    std::cout << label << '\t' << pc.first << '/' << pc.second << '\t' << double(pc.first) / pc.second << '\n';
  for (const auto& [pair, n] : confused) std::cout << "# confused\t" << pair.first << " -> " << pair.second << '\t' << n << '\n';
  std::cout << "# " << e.tested << " recognised, " << opt.protocol << ", " << ev.templates_per_class
            << " template(s) per class, seed " << ev.seed << ": accuracy " << e.accuracy()
            << ", correct but below the acceptance score " << e.false_rejection() << ", " << e.us_mean()
            << " us mean, " << e.us_p95() << " us p95\n"
            << "# rotation tolerance: as bound in " << opt.files.bindings_path() << ", else "
            << ev.rotation_tolerance_deg << " degrees\n";
}

void recognise_capture(const std::string& capture, const GestureFiles& files, bool json) {
  const auto bindings = files.bindings();
  const auto recogniser = files.recogniser(bindings);
  const auto strokes = drawn_strokes(capture).strokes;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& group : gestures::group_gesture_strokes(strokes)) {
    gestures::MultiStroke drawing;
    for (auto i : group) drawing.push_back(strokes[i].points);
    const bool barrel = strokes[group.front()].barrel;
    const auto r = recogniser.recognise(drawing);
    const auto role = gestures::decide_stroke_role(r, barrel, bindings);
    const char* kind = role.kind == gestures::StrokeRole::Kind::Command ? "command"
                       : role.kind == gestures::StrokeRole::Kind::Geometry ? "geometry" : "ignored";
    const std::string action = role.kind == gestures::StrokeRole::Kind::Command ? std::string(action_name(role.action)) : "";
    list.push_back({{"first_stroke", group.front()}, {"strokes", group.size()}, {"barrel", barrel},
                    {"gesture", r.name}, {"best", r.best}, {"score", r.score}, {"role", kind}, {"action", action}});
    if (!json)
      std::cout << group.front() << '\t' << group.size() << '\t' << (barrel ? "barrel" : "-") << '\t' << kind << '\t'
                << (action.empty() ? "-" : action) << '\t' << role.reason << '\n';
  }
  if (json) std::cout << nlohmann::json{{"capture", capture}, {"gestures", list}}.dump(2) << "\n";
}

void add_template(const std::string& name, const std::string& capture, const GestureFiles& files) {
  if (name.empty() || name.find_first_of(" \t|#") != std::string::npos || name[0] == '#')
    throw UserError("gesture name '" + name + "' must be one word without tabs, '|' or '#'");
  const auto strokes = drawn_strokes(capture).strokes;
  std::ostringstream line;
  line << name << "\t" << (std::getenv("USER") ? std::getenv("USER") : "user") << "\trecorded\t"
       << std::filesystem::path(capture).filename().string() << "\t";
  std::size_t points = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (i) line << " | ";
    for (std::size_t j = 0; j < strokes[i].points.size(); ++j) {
      const auto& p = strokes[i].points[j];
      line << (j ? " " : "") << p.x << ',' << p.y << ',' << std::llround(p.t_ms);
    }
    points += strokes[i].points.size();
  }
  // Read back before writing, so a template the reader would refuse never reaches the file.
  std::istringstream check(line.str() + "\n");
  gestures::read_stroke_dataset(check, capture);
  const auto path = std::filesystem::path(files.templates_path());
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream out(path, std::ios::app);
  if (!out) throw UserError(path.string() + ": cannot write");
  if (fresh) out << "# hexpen gesture templates of the user's (the ../shared/data/README.md TSV format)\n";
  out << line.str() << "\n";
  out.flush();
  if (!out) throw UserError(path.string() + ": write failed");
  std::cout << "added " << name << " (" << strokes.size() << " strokes, " << points << " points) to " << path.string()
            << "\n";
}

}  // namespace

void add_gestures_commands(CLI::App& app) {
  CLI::App* gestures = app.add_subcommand("gestures", "Pen gesture recognition");
  gestures->require_subcommand(1);
  auto opt = std::make_shared<EvalOptions>();
  auto& ev = opt->evaluation;
  CLI::App* eval = gestures->add_subcommand("eval", "Measure the recogniser on a labelled TSV dataset");
  eval->add_option("dataset", opt->dataset, "Dataset in the ../shared/data/README.md TSV format")->required();
  eval->add_option("--protocol", opt->protocol, "Where templates come from: the test subject or the others")
      ->check(CLI::IsMember({"user-dependent", "user-independent"}))
      ->capture_default_str();
  eval->add_option("--templates-per-class,-k", ev.templates_per_class, "Templates per class")->capture_default_str();
  eval->add_option("--seed", ev.seed, "Seed of the random choice of templates")->capture_default_str();
  eval->add_option("--rotation", ev.rotation_tolerance_deg, "Rotation tolerance in degrees of a class the bindings do not name")->capture_default_str();
  eval->add_option("--bindings", opt->files.bindings_file, "Bindings file giving classes their rotation tolerance (default ~/.config/hexpen/bindings.conf, else built in)");
  eval->add_option("--accept", ev.accept_score, "Acceptance score")->capture_default_str();
  eval->add_flag("--json", opt->json, "Print the figures as JSON");
  eval->callback([opt] { evaluate(*opt); });

  auto files = std::make_shared<GestureFiles>();
  auto capture = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* recognise = gestures->add_subcommand("recognise", "Recognise the gestures in a pen capture");
  recognise->add_option("capture", *capture, "Pen capture (evemu, libinput record, evtest, hid-recorder)")->required();
  recognise->add_option("--templates", files->user_templates, "The user's template file (default ~/.config/hexpen/gestures.tsv)");
  recognise->add_option("--bindings", files->bindings_file, "Bindings file (default ~/.config/hexpen/bindings.conf, else built in)");
  recognise->add_flag("--json", *json, "Print JSON");
  recognise->callback([=] { recognise_capture(*capture, *files, *json); });

  CLI::App* add = gestures->add_subcommand("add", "Add the strokes of a pen capture as a template of gesture NAME");
  add->add_option("name", *name, "Gesture name (a class of the bindings file to give it an action)")->required();
  add->add_option("capture", *capture, "Pen capture holding the gesture's strokes")->required();
  add->add_option("--templates", files->user_templates, "Template file to add to (default ~/.config/hexpen/gestures.tsv)");
  add->callback([=] { add_template(*name, *capture, *files); });
}

}  // namespace hexpen::app
