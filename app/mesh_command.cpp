// `hexpen mesh MODEL|--journal FILE.jou [--size S] --out FILE [--json]`: sweeps the model's
// volumes into one conformal all-hex mesh and prints its quality (core/sweep_mesher.hpp).
#include <chrono>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "core/cad_io.hpp"
#include "core/hex_quality.hpp"
#include "core/mesh_export.hpp"
#include "core/session.hpp"
#include "core/sweep_mesher.hpp"

namespace hexpen::app {
namespace {

struct MeshCommandOptions {
  std::string model, journal, out;
  double size = 0;
  bool json = false;
};

core::Model load(const MeshCommandOptions& opt) {
  if (opt.model.empty() == opt.journal.empty()) throw UserError("mesh: give either MODEL or --journal FILE.jou");
  if (!opt.model.empty()) return core::import_cad(opt.model);
  core::Session session("", std::filesystem::absolute(opt.journal).parent_path().string());
  core::run_journal(session, opt.journal);
  return session.model();
}

void mesh(const MeshCommandOptions& opt) {
  if (opt.size < 0) throw UserError("--size must be positive");
  const auto start = std::chrono::steady_clock::now();
  const core::Model model = load(opt);
  core::MeshOptions options;
  options.size = opt.size;
  const auto r = core::mesh_model(model, options);
  if (r.mesh.hexes.empty()) {
    std::string why;
    for (const auto& v : r.volumes) why += (why.empty() ? "" : "; ") + v.verdict.reason;
    throw UserError("mesh: no volume can be meshed: " + why);
  }
  core::write_mesh(r.mesh, r.scaled_jacobian, opt.out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Where each volume's worst hex is (its centre), and the mesh's: where to look in the viewer,
  // or to cut otherwise.
  auto worst_in = [&](int volume_id) -> nlohmann::json {
    for (const auto& block : r.mesh.blocks)
      if (block.volume_id == volume_id) return core::worst_hex(r.mesh, r.scaled_jacobian, &block).centre;
    return nullptr;
  };
  const auto worst = core::worst_hex(r.mesh, r.scaled_jacobian);
  nlohmann::json volumes = nlohmann::json::array(), unmeshed = nlohmann::json::array();
  for (const auto& v : r.volumes) {
    volumes.push_back({{"id", v.verdict.volume_id}, {"scheme", v.verdict.scheme}, {"hexes", v.hexes},
                       {"sj_min", v.sj_min}, {"sj_min_at", worst_in(v.verdict.volume_id)}, {"sj_mean", v.sj_mean},
                       {"sj_histogram", v.sj_histogram}, {"source_surface", v.verdict.source_surface},
                       {"sweep_direction", v.verdict.direction}});
    if (!v.verdict.sweepable) unmeshed.push_back({{"id", v.verdict.volume_id}, {"reason", v.verdict.reason}});
  }
  const auto& q = r.quality;
  const auto edges = core::summarise_edge_ratios(r.mesh);
  if (opt.json) {
    std::cout << nlohmann::json{{"hexes", r.mesh.hexes.size()}, {"nodes", r.mesh.nodes.size()}, {"size", r.size},
                                {"volumes", volumes}, {"unmeshed", unmeshed}, {"sj_min", q.min},
                                {"sj_min_volume", worst.volume_id}, {"sj_min_at", worst.centre}, {"sj_mean", q.mean},
                                {"sj_below_0_2", q.below_0_2}, {"sj_below_0_5", q.below_0_5},
                                {"sj_histogram", q.histogram}, {"edge_ratio_min", edges.min}, {"thin_hexes", edges.thin},
                                {"nonconformal_surfaces", r.nonconformal_surfaces},
                                {"nonconformal_surface_ids", r.nonconformal_surface_ids}, {"open_edges", r.open_edges},
                                {"unmet_interval_constraints", r.unmet_interval_constraints}, {"out", opt.out},
                                {"seconds", seconds}}
                     .dump(2)
              << "\n";
  } else {
    for (const auto& v : r.volumes)
      std::cout << "volume " << v.verdict.volume_id << "\t" << v.verdict.scheme << "\t" << v.hexes << " hexes\tsj min "
                << v.sj_min << " mean " << v.sj_mean << (v.verdict.sweepable ? "" : "\t" + v.verdict.reason) << "\n";
    std::cout << r.mesh.hexes.size() << " hexes, " << r.mesh.nodes.size() << " nodes, size " << r.size
              << ", scaled Jacobian min " << q.min << " (volume " << worst.volume_id << ", at " << worst.centre[0] << " "
              << worst.centre[1] << " " << worst.centre[2] << ") mean " << q.mean << ", below 0.2: " << q.below_0_2
              << ", below 0.5: " << q.below_0_5 << ", least edge ratio " << edges.min << " (" << edges.thin
              << " thin), nonconformal surfaces " << r.nonconformal_surfaces
              << ", open edges " << r.open_edges << ", unmet interval constraints " << r.unmet_interval_constraints << ", "
              << seconds << " s -> " << opt.out << "\n";
  }
  if (!unmeshed.empty()) std::cerr << "hexpen mesh: " << unmeshed.size() << " volume(s) not meshed (see above)\n";
  if (!r.nonconformal_surface_ids.empty()) {
    std::cerr << "hexpen mesh: not conformal on surface(s)";
    for (std::size_t k = 0; k < r.nonconformal_surface_ids.size(); ++k) std::cerr << (k ? ", " : " ") << r.nonconformal_surface_ids[k];
    std::cerr << ": the volumes on either side meshed it differently\n";
  }
}

}  // namespace

void add_mesh_command(CLI::App& app) {
  auto opt = std::make_shared<MeshCommandOptions>();
  CLI::App* cmd = app.add_subcommand("mesh", "Sweep the model's volumes into one conformal all-hex mesh");
  cmd->add_option("model", opt->model, "CAD file (STEP, IGES, BREP)");
  cmd->add_option("--journal", opt->journal, "Journal whose resulting model is meshed");
  cmd->add_option("--size", opt->size, "Target edge length (default: about 2000 hexes)");
  cmd->add_option("--out", opt->out, "Mesh file: .msh (Gmsh 4.1), .vtu, .inp (Abaqus) or .exo (Exodus II)")->required();
  cmd->add_flag("--json", opt->json, "Print the figures as JSON");
  cmd->callback([opt] { mesh(*opt); });
}

}  // namespace hexpen::app
