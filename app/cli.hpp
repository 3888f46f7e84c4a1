#pragma once
// The `hexpen` command line: each area registers its subcommands here, and main() maps what
// they throw to exit codes (0 ok, 1 user error, 2 internal error).
#include <CLI/CLI.hpp>

#include <stdexcept>

namespace hexpen::app {

// A mistake of the user's (bad argument, unreadable file): exit code 1, one line.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void add_demo_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_replay_command(CLI::App& app);
void add_device_commands(CLI::App& app);
void add_strokes_commands(CLI::App& app);
void add_gestures_commands(CLI::App& app);

}  // namespace hexpen::app
