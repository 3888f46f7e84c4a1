#pragma once
// Gesture bindings: which gesture runs which action, how far it may be rotated, and whether it
// counts without the barrel button. The file format is documented in data/gestures/bindings.conf.
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gestures/recogniser.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::gestures {

// The pen session's actions a gesture can trigger.
enum class GestureAction {
  Webcut,          // webcut with the current cutting sheet
  Sweep,           // sweep the current stroke into a cutting sheet
  Extend,          // extend the picked surface into a cutting sheet
  Offset,          // offset the current entity
  Trim,            // trim the current entity at the picked one
  ToggleSnapping,
  Accept,
  Cancel,
  Undo,
  Redo,
  ImprintMerge,    // imprint volume all, merge volume all
  Mesh,
};

std::string_view action_name(GestureAction action);
std::optional<GestureAction> parse_action(std::string_view name);

struct GestureBinding {
  std::string gesture;
  double rotation_deg = 30;
  GestureAction action = GestureAction::Accept;
  bool without_button = false;  // WHEN = always
};

struct GestureBindings {
  std::vector<GestureBinding> list;
  const GestureBinding* find(std::string_view gesture) const;
  // How far the gesture may be turned: its binding's rotation, else `unbound_deg`.
  double rotation_of(std::string_view gesture, double unbound_deg = 30) const;
};

// Throws DatasetError naming the source and line of a malformed binding.
GestureBindings read_gesture_bindings(std::istream& in, const std::string& source_name);
GestureBindings read_gesture_bindings_file(const std::string& path);

// A recogniser holding every template, each with its class's rotation tolerance (30 degrees
// for a class without a binding).
Recogniser make_recogniser(const std::vector<LabelledSample>& templates, const GestureBindings& bindings);

}  // namespace hexpen::gestures
