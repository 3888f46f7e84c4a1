// `hexpen view MODEL [--device PATH | --replay CAPTURE]`: the interactive viewer
// (render/viewer.hpp) on a model, driven by the mouse, a live tablet, or a capture replayed at
// its recorded pace. Every command it runs goes to the journal (by default the first free
// hexpenNN.jou in the working directory, as Cubit's cubitNN.jou), flushed as it is done.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "app/pen_strokes.hpp"
#include "core/session.hpp"
#include "input/pen_source.hpp"
#include "input/replay_summary.hpp"
#include "render/viewer.hpp"

namespace hexpen::app {
namespace {

struct ViewCommandOptions {
  std::string model, device, replay, journal_out, size = "1200x900";
  render::ViewerOptions viewer;
  GestureFiles files;
  bool json = false, hidden = false, no_hud = false, no_vsync = false;
};

std::string first_free_journal() {
  for (int n = 1; n < 1000; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "hexpen%02d.jou", n);
    if (!std::filesystem::exists(name)) return name;
  }
  throw UserError("hexpen01.jou .. hexpen999.jou all exist here: give --journal-out");
}

void run_view(ViewCommandOptions opt) {
  std::tie(opt.viewer.width, opt.viewer.height) = window_size(opt.size);
  opt.viewer.visible = !opt.hidden, opt.viewer.hud = !opt.no_hud, opt.viewer.vsync = !opt.no_vsync;
  if (!opt.device.empty() && !opt.replay.empty()) throw UserError("give --device or --replay, not both");
  const std::string journal = opt.journal_out.empty() ? first_free_journal() : opt.journal_out;

  std::unique_ptr<input::PenSource> source;
  std::pair<double, double> area{0, 0};
  if (!opt.replay.empty()) {
    const auto capture = drawn_strokes(opt.replay);  // also says when the capture has no strokes
    source = input::open_recording_source(opt.replay, input::RecordingFormat::Auto, capture.device_index, true);
    area = {capture.width_mm, capture.height_mm};
  } else if (!opt.device.empty()) {
    try {
      source = opt.device.find("hidraw") != std::string::npos ? input::open_hidraw_source(opt.device)
                                                              : input::open_evdev_source(opt.device);
    } catch (const input::RecordingError& e) {
      throw UserError(e.what());
    }
    area = source->area_mm();
  }

  core::Session session(journal);
  session.execute("import \"" + std::filesystem::absolute(opt.model).string() + "\"");
  const auto bindings = opt.files.bindings();
  const auto report = render::run_viewer(session, opt.files.recogniser(bindings), bindings, source.get(), area, opt.viewer);

  if (opt.json) {
    nlohmann::json outcomes = nlohmann::json::array();
    for (const auto& o : report.outcomes) outcomes.push_back(outcome_json(o));
    std::cout << nlohmann::json{{"model", opt.model}, {"journal_file", journal}, {"journal", session.history()},
                                {"strokes", outcomes}, {"volumes", session.model().volumes().size()},
                                {"frames", report.frames}, {"frame_ms_mean", report.frame_ms_mean},
                                {"frame_ms_p95", report.frame_ms_p95}, {"frame_ms_max", report.frame_ms_max},
                                {"triangles", report.triangles}, {"ink_samples", report.ink_samples},
                                {"ink_latency_ms_mean", report.ink_latency_ms_mean},
                                {"ink_latency_ms_max", report.ink_latency_ms_max},
                                {"ink_frames_late", report.ink_frames_late}, {"picks", report.picks}, {"cut_suggestions", report.cut_suggestions},
                                {"source_end", report.source_end}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << report.frames << " frames, " << report.frame_ms_mean << " ms mean, " << report.frame_ms_p95
            << " ms p95 per frame; " << report.triangles << " triangles; journal " << journal << " ("
            << session.history().size() << " commands)\n";
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto opt = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Open the viewer: draw on the model with a tablet or the mouse");
  cmd->add_option("model", opt->model, "CAD file (STEP, IGES, BREP)")->required();
  cmd->add_option("--device", opt->device, "Tablet device: /dev/input/eventN (evdev) or /dev/hidrawN");
  cmd->add_option("--replay", opt->replay, "Pen capture replayed at its recorded pace");
  cmd->add_option("--journal-out", opt->journal_out, "Journal to write (default: first free hexpenNN.jou here)");
  cmd->add_option("--size", opt->size, "Window size WxH")->capture_default_str();
  cmd->add_option("--view", opt->viewer.view, "Starting view")
      ->check(CLI::IsMember({"iso", "top", "front"}))
      ->capture_default_str();
  cmd->add_option("--frames", opt->viewer.max_frames, "Close after this many frames (0: when closed)");
  cmd->add_option("--seconds", opt->viewer.max_seconds, "Close after this many seconds (0: when closed)");
  cmd->add_flag("--exit-after-replay", opt->viewer.exit_after_replay, "Close once the replay is done");
  cmd->add_option("--screenshot", opt->viewer.screenshot, "Write the last frame as a PNG");
  cmd->add_flag("--hidden", opt->hidden, "A hidden window (benchmarks)");
  cmd->add_flag("--no-hud", opt->no_hud, "No HUD");
  cmd->add_flag("--medial", opt->viewer.medial, "Start with the medial object shown (O toggles)");
  cmd->add_flag("--cuts", opt->viewer.cuts, "Start with the ideal cutting positions shown (C toggles)");
  cmd->add_flag("--no-vsync", opt->no_vsync, "Do not wait for the display's refresh (frame-time measurements)");
  cmd->add_option("--templates", opt->files.user_templates, "The user's template file");
  cmd->add_option("--bindings", opt->files.bindings_file, "Bindings file");
  cmd->add_flag("--json", opt->json, "Print the frame and ink figures and the strokes' outcomes as JSON");
  cmd->callback([opt] { run_view(*opt); });
}

}  // namespace hexpen::app
