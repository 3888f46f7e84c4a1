#include "gestures/gesture_bindings.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

namespace hexpen::gestures {
namespace {

constexpr std::array<std::pair<GestureAction, std::string_view>, 12> kActionNames{{
    {GestureAction::Webcut, "webcut"},
    {GestureAction::Sweep, "sweep"},
    {GestureAction::Extend, "extend"},
    {GestureAction::Offset, "offset"},
    {GestureAction::Trim, "trim"},
    {GestureAction::ToggleSnapping, "toggle-snapping"},
    {GestureAction::Accept, "accept"},
    {GestureAction::Cancel, "cancel"},
    {GestureAction::Undo, "undo"},
    {GestureAction::Redo, "redo"},
    {GestureAction::ImprintMerge, "imprint-merge"},
    {GestureAction::Mesh, "mesh"},
}};

}  // namespace

std::string_view action_name(GestureAction action) {
  for (const auto& [a, name] : kActionNames)
    if (a == action) return name;
  return "?";
}

std::optional<GestureAction> parse_action(std::string_view name) {
  for (const auto& [a, n] : kActionNames)
    if (n == name) return a;
  return std::nullopt;
}

const GestureBinding* GestureBindings::find(std::string_view gesture) const {
  for (const auto& b : list)
    if (b.gesture == gesture) return &b;
  return nullptr;
}

GestureBindings read_gesture_bindings(std::istream& in, const std::string& source_name) {
  GestureBindings bindings;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    auto fail = [&](const std::string& what) {
      throw DatasetError(source_name + ":" + std::to_string(line_no) + ": " + what);
    };
    if (w.size() != 4) fail("expected GESTURE ROTATION ACTION WHEN, got " + std::to_string(w.size()) + " words");
    GestureBinding b;
    b.gesture = w[0];
    try {
      std::size_t used = 0;
      b.rotation_deg = std::stod(w[1], &used);
      if (used != w[1].size() || !std::isfinite(b.rotation_deg) || b.rotation_deg < 0 || b.rotation_deg > 180)
        throw std::invalid_argument(w[1]);
    } catch (const std::logic_error&) {
      fail("rotation '" + w[1] + "' is not a number of degrees from 0 to 180");
    }
    const auto action = parse_action(w[2]);
    if (!action) fail("unknown action '" + w[2] + "'");
    b.action = *action;
    if (w[3] != "always" && w[3] != "button") fail("WHEN must be 'always' or 'button', not '" + w[3] + "'");
    b.without_button = w[3] == "always";
    if (bindings.find(b.gesture)) fail("gesture '" + b.gesture + "' is bound twice");
    bindings.list.push_back(std::move(b));
  }
  return bindings;
}

GestureBindings read_gesture_bindings_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DatasetError(path + ": cannot open: " + std::strerror(errno));
  return read_gesture_bindings(in, path);
}

double GestureBindings::rotation_of(std::string_view gesture, double unbound_deg) const {
  const GestureBinding* b = find(gesture);
  return b ? b->rotation_deg : unbound_deg;
}

Recogniser make_recogniser(const std::vector<LabelledSample>& templates, const GestureBindings& bindings) {
  Recogniser recogniser;
  for (const auto& t : templates) recogniser.add(t.label, t.strokes, bindings.rotation_of(t.label));
  return recogniser;
}

}  // namespace hexpen::gestures
