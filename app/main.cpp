// hexpen: decompose a CAD solid into hex-meshable pieces by drawing on it with a pen tablet.
#include <iostream>

#include "app/cli.hpp"
#include "core/command.hpp"
#include "core/model.hpp"
#include "gestures/stroke_dataset.hpp"
#include "input/evdev_recording.hpp"
#include "render/render_error.hpp"

#ifndef HEXPEN_VERSION
#define HEXPEN_VERSION "unknown"
#endif

namespace {

// Errors that name the user's file, line or argument at fault; anything else is our bug.
bool is_user_error(const std::exception& e) {
  return dynamic_cast<const hexpen::app::UserError*>(&e) ||
         dynamic_cast<const hexpen::input::RecordingError*>(&e) ||
         dynamic_cast<const hexpen::gestures::DatasetError*>(&e) ||
         dynamic_cast<const hexpen::core::ModelError*>(&e) ||
         dynamic_cast<const hexpen::core::CommandError*>(&e) ||
         dynamic_cast<const hexpen::render::RenderError*>(&e);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hexpen: decompose a CAD solid into hex-meshable pieces by drawing on it", "hexpen"};
  app.set_version_flag("--version", std::string("hexpen ") + HEXPEN_VERSION);
  app.require_subcommand(1);
  hexpen::app::add_demo_command(app);
  hexpen::app::add_run_command(app);
  hexpen::app::add_replay_command(app);
  hexpen::app::add_device_commands(app);
  hexpen::app::add_strokes_commands(app);
  hexpen::app::add_gestures_commands(app);
  hexpen::app::add_mesh_command(app);
  hexpen::app::add_session_command(app);
  hexpen::app::add_analyze_command(app);
  hexpen::app::add_snapshot_command(app);
  hexpen::app::add_view_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    if (is_user_error(e)) {
      std::cerr << "hexpen: " << e.what() << "\n";
      return 1;
    }
    std::cerr << "hexpen: internal error: " << e.what() << "\n";
    return 2;
  } catch (...) {
    std::cerr << "hexpen: internal error\n";
    return 2;
  }
  return 0;
}
