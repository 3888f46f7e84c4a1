// `hexpen replay FILE`: decodes a recorded pen session through the same decoders as live devices
// and prints what it holds, per device, as one JSON object.
#include <chrono>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "input/replay_summary.hpp"

namespace hexpen::app {
namespace {

struct ReplayOptions {
  std::string file;
  std::string format = "auto";
  std::string samples_out, strokes_out;
};

void write_samples(const input::ReplayResult& r, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw UserError(path + ": cannot write");
  out << "device\ttime_us\tx_mm\ty_mm\tpressure\ttilt_x_deg\ttilt_y_deg\ttool\tbuttons\tin_proximity\tcontact\n";
  for (std::size_t d = 0; d < r.devices.size(); ++d)
    for (const auto& s : r.devices[d].samples)
      out << d << '\t' << s.time_us << '\t' << s.x_mm << '\t' << s.y_mm << '\t' << s.pressure << '\t'
          << s.tilt_x_deg << '\t' << s.tilt_y_deg << '\t' << input::tool_name(s.tool) << '\t'
          << s.buttons << '\t' << s.in_proximity << '\t' << s.contact << '\n';
}

void write_strokes(const input::ReplayResult& r, const std::string& path) {
  nlohmann::json strokes = nlohmann::json::array();
  for (std::size_t d = 0; d < r.devices.size(); ++d)
    for (const auto& st : r.devices[d].stroke_list) {
      nlohmann::json points = nlohmann::json::array();
      for (const auto& s : st.samples)
        points.push_back({s.time_us, s.x_mm, s.y_mm, s.pressure, s.tilt_x_deg, s.tilt_y_deg});
      strokes.push_back({{"device", d}, {"tool", input::tool_name(st.tool)},
                         {"buttons_held", st.buttons_held},
                         {"points", points}});
    }
  std::ofstream out(path);
  if (!out) throw UserError(path + ": cannot write");
  out << nlohmann::json{{"point_fields", {"time_us", "x_mm", "y_mm", "pressure", "tilt_x_deg", "tilt_y_deg"}},
                        {"strokes", strokes}}
             .dump()
      << "\n";
}

void run(const ReplayOptions& opt) {
  auto start = std::chrono::steady_clock::now();
  input::RecordingFormat format;
  try {
    format = input::parse_recording_format(opt.format);
  } catch (const std::invalid_argument& e) {
    throw UserError(std::string("--format: ") + e.what());
  }
  const bool keep = !opt.samples_out.empty() || !opt.strokes_out.empty();
  input::ReplayResult r = input::replay_recording(opt.file, format, keep);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json devices = nlohmann::json::array();
  for (const auto& d : r.devices)
    devices.push_back({{"name", d.name},
                       {"vid_pid", usb_id(d.vendor, d.product)},
                       {"events", d.events},
                       {"frames", d.frames},
                       {"proximity_in", d.proximity_in},
                       {"strokes", d.strokes},
                       {"pressure_frames", d.pressure_frames},
                       {"max_pressure_raw", d.max_pressure_raw},
                       {"tools", d.tools},
                       {"tilt", d.tilt},
                       {"decoded", d.decoded},
                       {"protocol", d.protocol}});
  if (!opt.samples_out.empty()) write_samples(r, opt.samples_out);
  if (!opt.strokes_out.empty()) write_strokes(r, opt.strokes_out);
  std::cout << nlohmann::json{{"format", r.format}, {"devices", devices}, {"seconds", seconds}}.dump(2)
            << "\n";
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto opt = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "Decode a recorded pen session and summarise it as JSON");
  cmd->add_option("file", opt->file, "Recording: evemu-record or hid-recorder text")->required();
  cmd->add_option("--format", opt->format, "auto, evemu, libinput-record, evtest or hid-recorder")
      ->capture_default_str();
  cmd->add_option("--samples", opt->samples_out, "Write every decoded sample as TSV");
  cmd->add_option("--strokes", opt->strokes_out, "Write the strokes (contact down to up) as JSON");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace hexpen::app
