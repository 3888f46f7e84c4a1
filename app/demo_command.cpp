// `hexpen demo`: the main job on the bundled default model. It builds the two-hole block, writes
// it as STEP, replays the bundled pen capture on it through the pen session (a stroke between
// the holes, an alpha to cut, a triangle to imprint and merge, a rectangle to mesh), which
// records its journal, then writes the decomposed STEP, the all-hex mesh and pictures before and
// after, checks the same cut typed as a journal, and prints the quality.
#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/pen_strokes.hpp"
#include "core/cad_io.hpp"
#include "core/mesh_export.hpp"
#include "core/sweep_mesher.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"
#include "pen/pen_session.hpp"
#include "render/render_error.hpp"
#include "render/snapshot.hpp"

namespace hexpen::app {
namespace {

struct DemoOptions {
  std::string out_dir = "hexpen-demo";
  std::string journal = HEXPEN_DATA_DIR "/demo/cut_between_holes.jou";
  std::string capture = HEXPEN_DATA_DIR "/demo/two_hole_block_session.evemu";
  bool json = false;
  bool picture = true;
};

nlohmann::json summary_json(const core::ModelSummary& s) {
  return {{"volumes", s.volumes}, {"surfaces", s.surfaces}, {"curves", s.curves},
          {"vertices", s.vertices}, {"volume", s.volume},   {"area", s.area},
          {"bbox", s.bbox}};
}

void run_demo(const DemoOptions& opt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec) throw UserError(opt.out_dir + ": cannot create directory: " + ec.message());
  auto out = [&](const std::string& name) { return (fs::path(opt.out_dir) / name).string(); };

  // The bundled model, written and read back.
  const core::Model model = core::make_two_hole_block();
  const std::string step_path = out("two_hole_block.step");
  core::export_step(model, step_path);
  const core::ModelSummary written = model.summary();
  const core::ModelSummary reread = core::import_cad(step_path).summary();

  // The main job: the bundled pen capture replayed through the pen session, seen from the top
  // (a stroke between the holes, alpha to cut, triangle to imprint and merge, rectangle to mesh).
  const std::string journal = out("session.jou");
  fs::remove(journal, ec);
  core::Session session(journal, opt.out_dir);
  session.execute("import \"" + fs::absolute(step_path).string() + "\"");
  const pen::Viewport viewport;
  const GestureFiles files;
  const auto bindings = files.bindings();
  pen::PenSession pen(session, pen::framed_model_view(session.model(), "top", viewport), viewport,
                      files.recogniser(bindings), bindings);
  std::optional<render::Scene> before;  // the uncut model's regions with the first stroke and its sheet
  const auto replayed = replay_capture(pen, drawn_strokes(opt.capture), [&](const ReplayedGesture& r) {
    if (!before && r.outcome.role == "geometry") {
      before = render::region_scene(session.model());
      render::add_pen_state(pen, *before);
    }
  });
  const std::string decomposed_path = out("two_hole_block_decomposed.step");
  session.execute("export step \"" + fs::absolute(decomposed_path).string() + "\"");
  const core::Model& decomposed = session.model();
  const core::TopologyReport topo = decomposed.topology();
  const core::MeshResult mesh = pen.last_mesh() ? *pen.last_mesh() : core::mesh_model(decomposed, {});
  const std::string mesh_path = out("two_hole_block.msh");
  core::write_mesh(mesh.mesh, mesh.scaled_jacobian, mesh_path);

  // The same cut typed as a journal must give the same pieces; it runs in typed/ beside a copy
  // of the model, so its export does not replace the pen session's.
  const fs::path typed_dir = fs::path(opt.out_dir) / "typed";
  fs::create_directories(typed_dir, ec);
  fs::copy_file(step_path, typed_dir / "two_hole_block.step", fs::copy_options::overwrite_existing, ec);
  core::Session typed_session("", typed_dir.string());
  std::size_t typed_volumes = 0;
  std::string typed_note;
  try {
    core::run_journal(typed_session, opt.journal);
    typed_volumes = typed_session.model().volumes().size();
  } catch (const core::CommandError& e) {
    typed_note = e.what();
  }

  std::vector<std::string> pngs;
  std::string picture_note;
  if (opt.picture) {
    try {
      render::SnapshotOptions view;
      if (before) render::write_png(render::snapshot(*before, {}, view), out("before.png")), pngs.push_back(out("before.png"));
      render::write_png(render::snapshot(render::region_scene(decomposed), {}, view), out("after.png"));
      pngs.push_back(out("after.png"));
      render::write_png(render::mesh_snapshot(mesh.mesh, mesh.scaled_jacobian, decomposed, view), out("mesh.png"));
      pngs.push_back(out("mesh.png"));
    } catch (const render::RenderError& e) {
      picture_note = e.what();
    }
  }

  if (opt.json) {
    nlohmann::json strokes = nlohmann::json::array();
    for (const auto& r : replayed) strokes.push_back(outcome_json(r.outcome));
    nlohmann::json volumes = nlohmann::json::array();
    for (const auto& v : decomposed.volumes())
      volumes.push_back({{"id", v.id}, {"volume", v.volume}, {"faces", v.surfaces}});
    nlohmann::json j = {{"model", "two-hole block 100 x 60 x 40 mm"},
                        {"step", step_path},
                        {"summary", summary_json(written)},
                        {"step_reread", summary_json(reread)},
                        {"capture", opt.capture},
                        {"strokes", strokes},
                        {"journal", journal},
                        {"commands", session.history()},
                        {"decomposed", summary_json(decomposed.summary())},
                        {"decomposed_step", decomposed_path},
                        {"volumes", volumes},
                        {"shared_surfaces", topo.shared_surfaces},
                        {"free_surfaces", topo.free_surfaces},
                        {"png", pngs},
                        {"mesh", {{"path", mesh_path}, {"hexes", mesh.mesh.hexes.size()}, {"nodes", mesh.mesh.nodes.size()},
                                  {"sj_min", mesh.quality.min}, {"sj_mean", mesh.quality.mean},
                                  {"sj_below_0_5", mesh.quality.below_0_5},
                                  {"nonconformal_surfaces", mesh.nonconformal_surfaces}}},
                        {"typed_journal", {{"path", opt.journal}, {"volumes", typed_volumes}, {"error", typed_note}}}};
    if (!picture_note.empty()) j["png_skipped"] = picture_note;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "hexpen demo: two-hole block 100 x 60 x 40 mm, holes along z and y\n"
            << "  wrote " << step_path << " (" << written.surfaces << " surfaces, " << written.volume
            << " mm^3; read back: " << reread.surfaces << " surfaces, " << reread.volume << " mm^3)\n"
            << "  pen session (" << opt.capture << ", drawn in the top view):\n";
  for (const auto& r : replayed)
    std::cout << "    " << r.outcome.role << (r.outcome.action.empty() ? "" : " " + r.outcome.action) << ": "
              << r.outcome.message << "\n";
  std::cout << "  journal " << journal << ":\n";
  for (const auto& line : session.history()) std::cout << "    " << line << "\n";
  for (const auto& v : decomposed.volumes())
    std::cout << "  volume " << v.id << ": " << v.volume << " mm^3, " << v.surfaces << " surfaces\n";
  std::cout << "  " << topo.shared_surfaces << " shared surface(s), " << topo.free_surfaces << " free; wrote "
            << decomposed_path << "\n";
  for (const auto& v : mesh.volumes)
    std::cout << "  mesh of volume " << v.verdict.volume_id << ": " << v.verdict.scheme << ", " << v.hexes
              << " hexes, scaled Jacobian min " << v.sj_min << " mean " << v.sj_mean << "\n";
  std::cout << "  quality: " << mesh.mesh.hexes.size() << " hexes, scaled Jacobian min " << mesh.quality.min
            << ", mean " << mesh.quality.mean << ", below 0.5: " << mesh.quality.below_0_5 << "; "
            << mesh.nonconformal_surfaces << " nonconformal surfaces; wrote " << mesh_path << "\n";
  for (const auto& png : pngs) std::cout << "  wrote " << png << "\n";
  if (!picture_note.empty()) std::cout << "  pictures skipped: " << picture_note << "\n";
  std::cout << "  the same cut typed (" << opt.journal << "): "
            << (typed_note.empty() ? std::to_string(typed_volumes) + " volumes" : typed_note) << "\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto opt = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "Run the main job on the bundled default model");
  cmd->add_option("--out", opt->out_dir, "Directory for the files the demo writes")
      ->capture_default_str();
  cmd->add_option("--journal", opt->journal, "Decomposition journal to run on the block")
      ->capture_default_str();
  cmd->add_option("--capture", opt->capture, "Pen capture replayed on the block, seen from the top")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print the summary as JSON");
  cmd->add_flag("!--no-picture", opt->picture, "Do not render the PNG picture");
  cmd->callback([opt] { run_demo(*opt); });
}

}  // namespace hexpen::app
