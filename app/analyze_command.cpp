// `hexpen analyze MODEL [--json OUT] [--mo OUT.vtp]`: the medial object of each volume
// (core/medial_object.hpp): its sheets, flaps, junction curves by valence and vertices; the
// sweepable groups, two-manifold and non-manifold, with their sweep directions; the M- and
// N-junctions (core/medial_grouping.hpp); and the ideal cutting positions, each with journal
// commands that cut there (core/cut_suggestions.hpp).
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "core/cad_io.hpp"
#include "core/cut_suggestions.hpp"
#include "core/medial_database.hpp"
#include "core/medial_export.hpp"
#include "core/medial_object.hpp"

namespace hexpen::app {
namespace {

struct AnalyzeOptions {
  std::string model, json_out, mo_out;
  double spacing = 0;
};

nlohmann::json entity_json(const core::MedialEntity& e) {
  return {{"id", e.id}, {"bbox", e.bbox}, {"centre", e.centre}, {"defining", e.defining}};
}

// The database of seed 000 (core/medial_database.hpp), both ways between MO and B-rep.
nlohmann::json database_json(const core::MedialDatabase& db) {
  nlohmann::json groups = nlohmann::json::array(), faces = nlohmann::json::array(), curves = nlohmann::json::array();
  for (const auto& g : db.groups) {
    auto j = entity_json(g);
    j["kind"] = g.kind, j["medial_faces"] = g.faces;
    groups.push_back(j);
  }
  for (const auto& f : db.faces) {
    auto j = entity_json(f);
    j["flap"] = f.flap, j["group"] = f.group, j["medial_curves"] = f.curves;
    faces.push_back(j);
  }
  for (const auto& c : db.curves) {
    auto j = entity_json(c);
    j["valence"] = c.valence, j["junction"] = c.junction ? std::string(1, c.junction) : "";
    j["medial_faces"] = c.faces;
    curves.push_back(j);
  }
  nlohmann::json brep = nlohmann::json::object();
  for (const auto& [entity, d] : db.of_brep) brep[entity] = {{"medial_faces", d.faces}, {"medial_curves", d.curves}};
  return {{"medial_groups", groups}, {"medial_faces", faces}, {"medial_curves", curves}, {"brep", brep}};
}

void analyze(const AnalyzeOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const core::Model model = core::import_cad(opt.model);
  const bool terminal = isatty(STDERR_FILENO);
  core::MedialOptions options;
  options.spacing = opt.spacing;
  int sheets = 0, flaps = 0, vertices = 0, two_manifold = 0, non_manifold = 0, m_junctions = 0, n_junctions = 0;
  std::vector<core::MedialSummary> for_vtp;  // only with --mo
  std::vector<core::CutSuggestion> cuts;
  nlohmann::json degenerate = nlohmann::json::array();
  std::map<int, int> by_valence;
  double sampling = 0, medial = 0, grouping = 0;
  nlohmann::json groups = nlohmann::json::array();
  nlohmann::json volumes = nlohmann::json::array();
  const auto ids = model.volume_ids();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (terminal) std::cerr << "\ranalyze: volume " << ids[i] << " (" << i + 1 << " of " << ids.size() << ")" << std::flush;
    auto m = core::medial_object(model, ids[i], options);
    sheets += int(m.sheets.size()), flaps += m.flaps(), vertices += m.vertices;
    for (auto [v, n] : m.curves_by_valence()) by_valence[v] += n;
    sampling += m.seconds_sampling, medial += m.seconds_medial, grouping += m.seconds_grouping;
    const auto first_id = int(groups.size());  // groups are numbered across the volumes
    for (const auto& g : m.groups) {
      (g.kind == "non_manifold" ? non_manifold : two_manifold) += 1;
      groups.push_back({{"id", first_id + g.id}, {"volume", ids[i]}, {"kind", g.kind}, {"sheets", g.sheets},
                        {"source_faces", g.source_faces}, {"target_faces", g.target_faces},
                        {"linking_faces", g.linking_faces}, {"sweep_direction", g.sweep_direction},
                        {"n_junctions", g.n_junctions}});
    }
    for (const auto& j : m.junctions) (j.kind == 'N' ? n_junctions : m_junctions) += 1;
    for (const auto& w : m.warnings) std::cerr << "analyze: warning: " << w << "\n";
    for (const auto& d : m.degenerate)
      degenerate.push_back({{"volume", ids[i]}, {"kind", d.kind}, {"entities", d.entities}, {"point", d.point}});
    for (auto& c : core::suggest_cuts(model, m)) {
      for (auto& g : c.groups) g += first_id;
      cuts.push_back(std::move(c));
    }
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : m.sheets)
      list.push_back({{"entities", {s.entity_a, s.entity_b}}, {"area", s.area}, {"centre", s.centre},
                      {"min_radius", s.min_radius}, {"max_radius", s.max_radius}, {"flap", s.flap}});
    volumes.push_back({{"id", ids[i]}, {"spacing", m.spacing}, {"samples", m.samples}, {"sheets", list},
                       {"database", database_json(core::medial_database(m))}});
    std::cout << "volume " << ids[i] << ": " << m.sheets.size() << " sheets (" << m.flaps() << " flaps, "
              << m.trimmed_sheets() << " trimmed), " << m.curves.size() << " junction curves, " << m.vertices
              << " vertices; spacing " << m.spacing << ", " << m.samples << " samples\n";
    if (!opt.mo_out.empty()) for_vtp.push_back(std::move(m));
  }
  if (terminal) std::cerr << "\r" << std::string(40, ' ') << "\r";
  nlohmann::json suggestions = nlohmann::json::array();
  for (const auto& c : cuts) {
    nlohmann::json sites = nlohmann::json::array();
    for (const auto& t : c.sites) sites.push_back({{"entity", t.entity}, {"points", t.points}});
    suggestions.push_back({{"volume", c.volume_id}, {"kind", c.kind}, {"junction_curve", c.curve}, {"sheet", c.sheet},
                           {"groups", c.groups},
                           {"touching_sites", sites}, {"commands", c.commands}});
  }
  nlohmann::json valence = nlohmann::json::object();
  for (auto [v, n] : by_valence) valence[std::to_string(v)] = n;
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json j = {
      {"mo",
       {{"sheets", sheets}, {"flaps", flaps}, {"trimmed_sheets", sheets - flaps}, {"curves_by_valence", valence},
        {"vertices", vertices}, {"degenerate", degenerate}}},
      {"groups", {{"two_manifold", two_manifold}, {"non_manifold", non_manifold}, {"list", groups}}},
      {"junctions", {{"M", m_junctions}, {"N", n_junctions}}},
      {"cut_suggestions", suggestions},
      {"volumes", volumes},
      {"seconds", {{"sampling", sampling}, {"medial", medial}, {"grouping", grouping}, {"total", total}}}};
  std::cout << sheets << " sheets, " << flaps << " flaps, " << sheets - flaps << " trimmed; curves by valence "
            << valence.dump() << "; " << vertices << " vertices; groups: " << two_manifold << " two-manifold, "
            << non_manifold << " non-manifold; junctions: " << m_junctions << " M, " << n_junctions << " N; "
            << cuts.size() << " cut suggestions; " << total << " s\n";
  for (const auto& g : groups)
    std::cout << "  group " << g["id"] << " (volume " << g["volume"] << ", " << g["kind"].get<std::string>() << "): from "
              << g["source_faces"].dump() << " to " << g["target_faces"].dump() << " along "
              << g["sweep_direction"].dump() << "\n";
  for (const auto& c : cuts) {
    std::cout << "  cut " << (c.kind == "m_junction" ? "between groups " : "along the sheet of group ")
              << nlohmann::json(c.groups).dump() << " at";
    for (const auto& t : c.sites) std::cout << " " << t.entity;
    std::cout << (c.commands.empty() ? ": no command fits\n" : ":\n");
    for (const auto& cmd : c.commands) std::cout << "    " << cmd << "\n";
  }
  if (!opt.mo_out.empty()) core::write_medial_vtp(for_vtp, cuts, opt.mo_out);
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
  cmd->add_option("--mo", opt->mo_out, "Write the medial object as VTK PolyData (.vtp) to this file");
  cmd->add_option("--spacing", opt->spacing, "Boundary sampling distance (default: thinnest wall / 8)");
  cmd->callback([opt] { analyze(*opt); });
}

}  // namespace hexpen::app
