// `hexpen analyze MODEL [--json OUT]`: the medial object of each volume (core/medial_object.hpp),
// its sheets, flaps, junction curves by valence and vertices, and the two-manifold sweepable
// groups. Non-manifold grouping, junction kinds and cut suggestions are not built yet.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "core/cad_io.hpp"
#include "core/medial_object.hpp"

namespace hexpen::app {
namespace {

struct AnalyzeOptions {
  std::string model, json_out;
  double spacing = 0;
};

void analyze(const AnalyzeOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const core::Model model = core::import_cad(opt.model);
  const bool terminal = isatty(STDERR_FILENO);
  core::MedialOptions options;
  options.spacing = opt.spacing;
  int sheets = 0, flaps = 0, vertices = 0;
  std::map<int, int> by_valence;
  double sampling = 0, medial = 0, grouping = 0;
  nlohmann::json groups = nlohmann::json::array();
  nlohmann::json volumes = nlohmann::json::array();
  const auto ids = model.volume_ids();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (terminal) std::cerr << "\ranalyze: volume " << ids[i] << " (" << i + 1 << " of " << ids.size() << ")" << std::flush;
    const auto m = core::medial_object(model, ids[i], options);
    sheets += int(m.sheets.size()), flaps += m.flaps(), vertices += m.vertices;
    for (auto [v, n] : m.curves_by_valence()) by_valence[v] += n;
    sampling += m.seconds_sampling, medial += m.seconds_medial, grouping += m.seconds_grouping;
    for (const auto& g : m.groups)
      groups.push_back({{"id", int(groups.size()) + 1}, {"volume", ids[i]}, {"kind", g.kind}, {"sheets", g.sheets},
                        {"source_faces", g.source_faces}, {"target_faces", g.target_faces},
                        {"sweep_direction", g.sweep_direction}});
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : m.sheets)
      list.push_back({{"entities", {s.entity_a, s.entity_b}}, {"area", s.area}, {"centre", s.centre},
                      {"min_radius", s.min_radius}, {"max_radius", s.max_radius}, {"flap", s.flap}});
    volumes.push_back({{"id", ids[i]}, {"spacing", m.spacing}, {"samples", m.samples}, {"sheets", list}});
    std::cout << "volume " << ids[i] << ": " << m.sheets.size() << " sheets (" << m.flaps() << " flaps, "
              << m.trimmed_sheets() << " trimmed), " << m.curves.size() << " junction curves, " << m.vertices
              << " vertices; spacing " << m.spacing << ", " << m.samples << " samples\n";
  }
  if (terminal) std::cerr << "\r" << std::string(40, ' ') << "\r";
  nlohmann::json valence = nlohmann::json::object();
  for (auto [v, n] : by_valence) valence[std::to_string(v)] = n;
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json j = {
      {"mo",
       {{"sheets", sheets}, {"flaps", flaps}, {"trimmed_sheets", sheets - flaps}, {"curves_by_valence", valence},
        {"vertices", vertices}, {"degenerate", nlohmann::json::array()}}},
      {"groups", {{"two_manifold", groups.size()}, {"list", groups}}},
      {"volumes", volumes},
      {"not_built", {"groups.non_manifold", "junctions", "cut_suggestions"}},
      {"seconds", {{"sampling", sampling}, {"medial", medial}, {"grouping", grouping}, {"total", total}}}};
  std::cout << sheets << " sheets, " << flaps << " flaps, " << sheets - flaps << " trimmed; curves by valence "
            << valence.dump() << "; " << vertices << " vertices; " << groups.size() << " two-manifold groups; " << total
            << " s\n";
  for (const auto& g : groups)
    std::cout << "  group " << g["id"] << " (volume " << g["volume"] << "): from " << g["source_faces"].dump() << " to "
              << g["target_faces"].dump() << " along " << g["sweep_direction"].dump() << "\n";
  if (!opt.json_out.empty()) {
    std::ofstream out(opt.json_out);
    if (!(out << j.dump(2) << "\n")) throw UserError(opt.json_out + ": cannot write");
  }
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto opt = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand("analyze", "The medial object of each volume");
  cmd->add_option("model", opt->model, "CAD file (STEP, IGES, BREP)")->required();
  cmd->add_option("--json", opt->json_out, "Write the figures as JSON to this file");
  cmd->add_option("--spacing", opt->spacing, "Boundary sampling distance (default: thinnest wall / 8)");
  cmd->callback([opt] { analyze(*opt); });
}

}  // namespace hexpen::app
