// `hexpen demo`: the main job on the bundled default model. It builds the two-hole block, writes
// it as STEP, runs the bundled decomposition journal on it through a Session (which records its
// own journal), sweeps the pieces into one all-hex mesh, renders a picture, then replays the
// bundled pen capture of the same decomposition through the pen session, and prints it all.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/pen_strokes.hpp"
#include "core/cad_io.hpp"
#include "core/mesh_export.hpp"
#include "core/sweep_mesher.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"
#include "input/tablet_mapping.hpp"
#include "pen/pen_session.hpp"
#include "render/render_error.hpp"
#include "render/snapshot.hpp"

namespace hexpen::app {
namespace {

struct DemoOptions {
  std::string out_dir = "out/demo";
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

  core::Model model = core::make_two_hole_block();
  const std::string step_path = (fs::path(opt.out_dir) / "two_hole_block.step").string();
  core::export_step(model, step_path);
  core::ModelSummary written = model.summary();
  core::ModelSummary reread = core::import_cad(step_path).summary();

  // The decomposition, as a user's session would record it.
  const std::string session_journal = (fs::path(opt.out_dir) / "session.jou").string();
  fs::remove(session_journal, ec);
  core::Session session(session_journal, opt.out_dir);
  const std::vector<core::CommandOutcome> outcomes = core::run_journal(session, opt.journal);
  const core::Model& decomposed = session.model();
  const core::TopologyReport topo = decomposed.topology();

  // The all-hex mesh of the pieces, and its quality.
  const core::MeshResult mesh = core::mesh_model(decomposed, {});
  const std::string mesh_path = (fs::path(opt.out_dir) / "two_hole_block.msh").string();
  core::write_mesh(mesh.mesh, mesh.scaled_jacobian, mesh_path);

  // The same decomposition drawn with the pen: the bundled capture, seen from the top.
  const std::string pen_journal = (fs::path(opt.out_dir) / "pen_session.jou").string();
  fs::remove(pen_journal, ec);
  core::Session pen_core(pen_journal);
  pen_core.execute("import \"" + fs::absolute(step_path).string() + "\"");
  const pen::Viewport viewport;
  const GestureFiles files;
  const auto bindings = files.bindings();
  pen::PenSession pen_session(pen_core, pen::framed_view("top", {0, 0, 0}, {100, 60, 40}, double(viewport.width) / viewport.height),
                              viewport, files.recogniser(bindings), bindings);
  const auto strokes = drawn_strokes(opt.capture);
  const input::TabletMapping mapping(strokes.width_mm, strokes.height_mm,
                                     {0, 0, double(viewport.width), double(viewport.height)});
  std::vector<pen::StrokeOutcome> pen_outcomes;
  for (const auto& g : pen::captured_gestures(strokes.strokes, mapping))
    pen_outcomes.push_back(pen_session.handle(g.pixels, g.barrel));

  std::string png_path, picture_note;
  if (opt.picture) {
    try {
      png_path = (fs::path(opt.out_dir) / "two_hole_block_decomposed.png").string();
      render::write_png(render::snapshot(decomposed), png_path);
    } catch (const render::RenderError& e) {
      png_path.clear();
      picture_note = e.what();
    }
  }

  if (opt.json) {
    nlohmann::json j = {{"model", "two-hole block 100 x 60 x 40 mm"},
                        {"step", step_path},
                        {"summary", summary_json(written)},
                        {"step_reread", summary_json(reread)},
                        {"journal", session_journal},
                        {"decomposed", summary_json(decomposed.summary())},
                        {"shared_surfaces", topo.shared_surfaces},
                        {"free_surfaces", topo.free_surfaces},
                        {"png", png_path},
                        {"mesh", {{"path", mesh_path}, {"hexes", mesh.mesh.hexes.size()}, {"nodes", mesh.mesh.nodes.size()},
                                  {"sj_min", mesh.quality.min}, {"sj_mean", mesh.quality.mean},
                                  {"nonconformal_surfaces", mesh.nonconformal_surfaces}}}};
    nlohmann::json volumes = nlohmann::json::array();
    for (const auto& v : decomposed.volumes())
      volumes.push_back({{"id", v.id}, {"volume", v.volume}, {"faces", v.surfaces}});
    j["volumes"] = volumes;
    if (!picture_note.empty()) j["png_skipped"] = picture_note;
    nlohmann::json pen_json = nlohmann::json::array();
    for (const auto& o : pen_outcomes) pen_json.push_back({{"role", o.role}, {"action", o.action}, {"message", o.message}});
    j["pen_session"] = {{"capture", opt.capture}, {"journal", pen_journal}, {"strokes", pen_json},
                        {"volumes", pen_core.model().volumes().size()},
                        {"sj_min", pen_session.last_mesh() ? pen_session.last_mesh()->quality.min : 0.0}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "hexpen demo: two-hole block 100 x 60 x 40 mm, holes along z and y\n"
            << "  volumes " << written.volumes << ", surfaces " << written.surfaces << ", curves "
            << written.curves << ", vertices " << written.vertices << "\n"
            << "  volume " << written.volume << " mm^3, area " << written.area << " mm^2\n"
            << "  bbox (" << written.bbox[0] << ", " << written.bbox[1] << ", " << written.bbox[2]
            << ") - (" << written.bbox[3] << ", " << written.bbox[4] << ", " << written.bbox[5]
            << ")\n"
            << "  wrote " << step_path << " (read back: " << reread.volumes << " volume, "
            << reread.surfaces << " surfaces, volume " << reread.volume << " mm^3)\n"
            << "  decomposition (" << opt.journal << "):\n";
  for (const auto& o : outcomes) std::cout << "    " << o.text << "  -> " << o.message << "\n";
  for (const auto& v : decomposed.volumes())
    std::cout << "  volume " << v.id << ": " << v.volume << " mm^3, " << v.surfaces << " surfaces\n";
  std::cout << "  " << topo.shared_surfaces << " shared surface(s), " << topo.free_surfaces
            << " free; journal " << session_journal << "\n";
  for (const auto& v : mesh.volumes)
    std::cout << "  mesh of volume " << v.verdict.volume_id << ": " << v.verdict.scheme << ", " << v.hexes
              << " hexes, scaled Jacobian min " << v.sj_min << " mean " << v.sj_mean << "\n";
  std::cout << "  wrote " << mesh_path << ": " << mesh.mesh.hexes.size() << " hexes, " << mesh.mesh.nodes.size()
            << " nodes, " << mesh.nonconformal_surfaces << " nonconformal surfaces\n";
  if (!png_path.empty()) std::cout << "  wrote " << png_path << "\n";
  std::cout << "  pen session (" << opt.capture << ", the same cut drawn with the pen):\n";
  for (const auto& o : pen_outcomes)
    std::cout << "    " << o.role << (o.action.empty() ? "" : " " + o.action) << ": " << o.message << "\n";
  std::cout << "  " << pen_core.model().volumes().size() << " volumes; journal " << pen_journal << "\n";
  if (!picture_note.empty()) std::cout << "  picture skipped: " << picture_note << "\n";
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
