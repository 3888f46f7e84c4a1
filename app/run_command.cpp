// `hexpen run FILE.jou [--json]`: executes a journal, then prints the model's volumes and how
// their surfaces are shared.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "core/session.hpp"

namespace hexpen::app {
namespace {

struct RunOptions {
  std::string journal;
  bool json = false;
  std::string journal_out;
};

nlohmann::json model_json(const core::Model& model, double seconds) {
  nlohmann::json volumes = nlohmann::json::array();
  double total = 0;
  for (const auto& v : model.volumes()) {
    volumes.push_back({{"id", v.id}, {"volume", v.volume}, {"faces", v.surfaces}});
    total += v.volume;
  }
  auto topo = model.topology();
  return {{"volumes", volumes},
          {"total_volume", total},
          {"bbox", model.summary().bbox},
          {"shared_faces", topo.shared_surfaces},
          {"free_faces", topo.free_surfaces},
          {"nonmanifold_faces", topo.nonmanifold_surfaces},
          {"unmerged_overlaps", model.unmerged_overlaps()},
          {"seconds", seconds}};
}

void run(const RunOptions& opt) {
  auto start = std::chrono::steady_clock::now();
  std::string base = std::filesystem::absolute(opt.journal).parent_path().string();
  core::Session session(opt.journal_out, base);
  // Each command is printed (and flushed) as soon as it is done: what a watcher of the output
  // has seen done is in the journal.
  auto print = [&](const core::CommandOutcome& o) {
    if (!opt.json) std::cout << o.text << "\n    " << o.message << " (" << o.seconds << " s)" << std::endl;
  };
  core::run_journal(session, opt.journal, print);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (opt.json) {
    std::cout << model_json(session.model(), seconds).dump(2) << "\n";
    return;
  }
  auto topo = session.model().topology();
  std::cout << session.model().volumes().size() << " volumes, " << topo.shared_surfaces
            << " shared surfaces, " << topo.free_surfaces << " free surfaces, " << seconds << " s\n";
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Execute a journal of decomposition commands");
  cmd->add_option("journal", opt->journal, "Journal file, one command per line")->required();
  cmd->add_flag("--json", opt->json, "Print the resulting volumes and shared faces as JSON");
  cmd->add_option("--journal-out", opt->journal_out,
                  "Append each executed command to this journal (flushed per command)");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace hexpen::app
