#include "app/pen_strokes.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "gestures/stroke_dataset.hpp"
#include "input/replay_summary.hpp"
#include "input/tablet_mapping.hpp"

namespace hexpen::app {
namespace {

std::filesystem::path user_config_dir() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "hexpen";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config/hexpen";
  return "hexpen-config";
}

}  // namespace

CaptureStrokes drawn_strokes(const std::string& capture) {
  const auto replay = input::replay_recording(capture, input::RecordingFormat::Auto, true);
  for (std::size_t d = 0; d < replay.devices.size(); ++d) {
    const auto& device = replay.devices[d];
    if (device.stroke_list.empty()) continue;
    CaptureStrokes c;
    c.device_index = d;
    for (const auto& s : device.stroke_list) c.strokes.push_back(drawn_stroke(s));
    c.width_mm = device.width_mm, c.height_mm = device.height_mm;
    if (c.width_mm <= 0 || c.height_mm <= 0)
      for (const auto& s : c.strokes)
        for (const auto& p : s.points) c.width_mm = std::max(c.width_mm, p.x), c.height_mm = std::max(c.height_mm, p.y);
    return c;
  }
  throw UserError(capture + ": no pen strokes in this capture");
}

std::vector<ReplayedGesture> replay_capture(pen::PenSession& pen, const CaptureStrokes& capture,
                                            const std::function<void(const ReplayedGesture&)>& after_each) {
  const auto& view = pen.viewport();
  const input::TabletMapping mapping(capture.width_mm, capture.height_mm, {0, 0, double(view.width), double(view.height)});
  std::vector<ReplayedGesture> done;
  for (auto& g : pen::captured_gestures(capture.strokes, mapping)) {
    auto outcome = pen.handle(g.pixels, g.barrel);
    done.push_back({std::move(g), std::move(outcome)});
    if (after_each) after_each(done.back());
  }
  return done;
}

nlohmann::json outcome_json(const pen::StrokeOutcome& o) {
  return {{"role", o.role},       {"gesture", o.gesture}, {"score", o.score},
          {"action", o.action},   {"primitive", o.primitive}, {"surface", o.surface},
          {"volume", o.volume},   {"commands", o.commands},  {"message", o.message}};
}

std::string GestureFiles::templates_path() const {
  return user_templates.empty() ? (user_config_dir() / "gestures.tsv").string() : user_templates;
}

std::string GestureFiles::bindings_path() const {
  if (!bindings_file.empty()) return bindings_file;
  const auto own = user_config_dir() / "bindings.conf";
  return std::filesystem::exists(own) ? own.string() : std::string(HEXPEN_DATA_DIR "/gestures/bindings.conf");
}

gestures::GestureBindings GestureFiles::bindings() const { return gestures::read_gesture_bindings_file(bindings_path()); }

gestures::Recogniser GestureFiles::recogniser(const gestures::GestureBindings& bindings) const {
  auto templates = gestures::read_stroke_dataset_file(HEXPEN_DATA_DIR "/gestures/templates.tsv");
  if (std::filesystem::exists(templates_path())) {
    auto own = gestures::read_stroke_dataset_file(templates_path());
    templates.insert(templates.end(), own.begin(), own.end());
  }
  return gestures::make_recogniser(templates, bindings);
}

}  // namespace hexpen::app
