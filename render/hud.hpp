#pragma once
// The heads-up display over the model (Dear ImGui): mode, last gesture, the snapping decision
// and other messages, the command log, undo and redo, toggles, the sweep verdicts and the
// mesh's quality histogram. Its buttons ask for the same actions as gestures and keys.
#include <string>
#include <vector>

struct GLFWwindow;

namespace hexpen::render {

struct HudState {
  std::string mode;                   // what the pen or mouse is doing now
  std::string last_gesture;           // "alpha 0.97 -> webcut"
  std::string message;                // the last stroke's or command's outcome
  std::vector<std::string> log;       // journal commands, oldest first
  std::vector<std::string> verdicts;  // sweep verdict per volume (of the preview, when shown)
  bool previewing = false;            // the verdicts are of the cut the current stroke would make
  bool can_undo = false, can_redo = false, snapping = true, regions = true, showing_mesh = false, medial = false;
  std::string mesh_summary;           // empty: no mesh yet
  std::vector<float> histogram;       // scaled Jacobian in tenths, counts
  double frame_ms = 0;
  std::string input;                  // the pen source, or "mouse"
  std::string picked;                 // Ctrl + click: "curve 4"
  bool cuts = false;                  // the ideal cutting positions are shown
  std::vector<std::string> cut_suggestions;  // where each lies: "volume 1 at surface 2 curve 8"
  std::vector<std::string> cut_commands;     // the command that cuts there ("": none fits)
};

enum class HudRequest {
  None, Undo, Redo, Accept, Cancel, ImprintMerge, Mesh, ToggleSnapping, ToggleRegions, ToggleMesh, ToggleMedial, Fit,
  ToggleCuts, ApplyCut  // ApplyCut: run suggestion Hud::chosen_cut()
};

class Hud {
 public:
  // Installs ImGui's GLFW callbacks, chained after those already set on the window.
  explicit Hud(GLFWwindow* window);
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  // True while the pointer is over the HUD: its clicks are not strokes.
  bool wants_pointer() const;
  bool wants_keyboard() const;  // a HUD field has the keyboard
  // Draws this frame's HUD; returns what a button asked for.
  HudRequest draw(const HudState& state);
  int chosen_cut() const { return chosen_cut_; }

 private:
  int chosen_cut_ = -1;
};

}  // namespace hexpen::render
