// `hexpen session MODEL --replay CAPTURE`: a captured pen session run headless through the whole
// pipeline (input, gestures, projection, commands, imprint and merge, mesh), as pen/pen_session.hpp
// describes; prints the journal it made and the mesh's quality.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/pen_strokes.hpp"
#include "core/mesh_export.hpp"
#include "core/session.hpp"
#include "pen/pen_session.hpp"
#include "render/render_error.hpp"
#include "render/snapshot.hpp"

namespace hexpen::app {
namespace {

struct SessionOptions {
  std::string model, capture, journal_out, mesh_out, png_out;
  std::string view = "iso";
  std::string size = "1200x900";
  GestureFiles files;
  bool json = false;
};


void run_session(const SessionOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const auto [width, height] = window_size(opt.size);
  const pen::Viewport viewport{width, height};
  if (!opt.journal_out.empty()) std::filesystem::remove(opt.journal_out);
  core::Session session(opt.journal_out);
  session.execute("import \"" + std::filesystem::absolute(opt.model).string() + "\"");
  const auto bindings = opt.files.bindings();
  pen::PenSession pen(session, pen::framed_model_view(session.model(), opt.view, viewport), viewport,
                      opt.files.recogniser(bindings), bindings);
  nlohmann::json outcomes = nlohmann::json::array();
  replay_capture(pen, drawn_strokes(opt.capture), [&](const ReplayedGesture& r) {
    auto entry = outcome_json(r.outcome);
    entry["first_stroke"] = r.gesture.first_stroke, entry["strokes"] = r.gesture.strokes;
    outcomes.push_back(std::move(entry));
    if (!opt.json)
      std::cout << "stroke " << r.gesture.first_stroke << ": " << r.outcome.role
                << (r.outcome.action.empty() ? "" : " " + r.outcome.action) << " — " << r.outcome.message << "\n";
  });

  // The mesh: the session's own if it ended with one, else made now when one is asked for.
  std::optional<core::MeshResult> mesh = pen.last_mesh();
  if (!mesh && !opt.mesh_out.empty()) mesh = core::mesh_model(session.model(), {});
  if (mesh && !opt.mesh_out.empty()) core::write_mesh(mesh->mesh, mesh->scaled_jacobian, opt.mesh_out);
  std::string png_note;
  if (!opt.png_out.empty()) {
    try {
      render::write_png(render::snapshot(session.model()), opt.png_out);
    } catch (const render::RenderError& e) {
      png_note = e.what();
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto topo = session.model().topology();
  nlohmann::json quality = nullptr;
  if (mesh)
    quality = {{"hexes", mesh->mesh.hexes.size()}, {"nodes", mesh->mesh.nodes.size()}, {"sj_min", mesh->quality.min},
               {"sj_mean", mesh->quality.mean}, {"sj_below_0_2", mesh->quality.below_0_2},
               {"sj_below_0_5", mesh->quality.below_0_5}, {"nonconformal_surfaces", mesh->nonconformal_surfaces}};
  if (opt.json) {
    std::cout << nlohmann::json{{"model", opt.model}, {"capture", opt.capture}, {"view", opt.view},
                                {"journal", session.history()}, {"strokes", outcomes},
                                {"volumes", session.model().volumes().size()},
                                {"shared_faces", topo.shared_surfaces}, {"mesh", quality},
                                {"png_skipped", png_note}, {"seconds", seconds}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << "journal:\n";
  for (const auto& line : session.history()) std::cout << "  " << line << "\n";
  std::cout << session.model().volumes().size() << " volumes, " << topo.shared_surfaces << " shared surfaces";
  if (mesh)
    std::cout << "; mesh " << mesh->mesh.hexes.size() << " hexes, scaled Jacobian min " << mesh->quality.min
              << " mean " << mesh->quality.mean;
  std::cout << "; " << seconds << " s\n";
  if (!png_note.empty()) std::cout << "picture skipped: " << png_note << "\n";
}

}  // namespace

void add_session_command(CLI::App& app) {
  auto opt = std::make_shared<SessionOptions>();
  CLI::App* cmd = app.add_subcommand("session", "Run a captured pen session on a model, headless");
  cmd->add_option("model", opt->model, "CAD file (STEP, IGES, BREP)")->required();
  cmd->add_option("--replay", opt->capture, "Pen capture (evemu, libinput record, evtest, hid-recorder)")->required();
  cmd->add_option("--view", opt->view, "The view the session was drawn in")
      ->check(CLI::IsMember({"iso", "top", "front"}))
      ->capture_default_str();
  cmd->add_option("--size", opt->size, "Window size WxH the tablet is mapped to")->capture_default_str();
  cmd->add_option("--journal-out", opt->journal_out, "Write the session's journal here");
  cmd->add_option("--mesh-out", opt->mesh_out, "Write the mesh here (.msh, .vtu, .inp, .exo)");
  cmd->add_option("--png-out", opt->png_out, "Render the decomposed model here");
  cmd->add_option("--templates", opt->files.user_templates, "The user's template file");
  cmd->add_option("--bindings", opt->files.bindings_file, "Bindings file");
  cmd->add_flag("--json", opt->json, "Print JSON");
  cmd->callback([opt] { run_session(*opt); });
}

}  // namespace hexpen::app
