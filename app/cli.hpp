#pragma once
// The `hexpen` command line: each area registers its subcommands here, and main() maps what
// they throw to exit codes (0 ok, 1 user error, 2 internal error).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace hexpen::app {

// A mistake of the user's (bad argument, unreadable file): exit code 1, one line.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "056a:0315": a USB vendor and product as lsusb and the device lists write them.
inline std::string usb_id(std::uint16_t vendor, std::uint16_t product) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendor, product);
  return text;
}

// "1200x900" as width and height, each 16..16384; UserError naming the option otherwise.
inline std::pair<int, int> window_size(const std::string& text, const std::string& option = "--size") {
  int w = 0, h = 0;
  if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 16384 || h > 16384)
    throw UserError(option + " '" + text + "': expected WxH, e.g. 1200x900");
  return {w, h};
}

void add_demo_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_replay_command(CLI::App& app);
void add_device_commands(CLI::App& app);
void add_strokes_commands(CLI::App& app);
void add_gestures_commands(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_session_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_snapshot_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace hexpen::app
