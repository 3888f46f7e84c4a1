#include "core/command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hexpen::core {
namespace {

struct Token {
  std::string text;
  bool quoted = false;
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == '#') break;
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      auto end = line.find(c, i + 1);
      if (end == std::string::npos) throw CommandError("unterminated quoted string");
      tokens.push_back({line.substr(i + 1, end - i - 1), true});
      i = end + 1;
      continue;
    }
    std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != ',' &&
           line[i] != '#')
      ++i;
    tokens.push_back({line.substr(start, i - start), false});
  }
  return tokens;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  bool done() const { return pos_ >= tokens_.size(); }
  bool peek(const char* word) const {
    return !done() && !tokens_[pos_].quoted && lower(tokens_[pos_].text) == word;
  }
  bool accept(const char* word) {
    if (!peek(word)) return false;
    ++pos_;
    return true;
  }
  void expect(const char* word) {
    if (!accept(word)) fail(std::string("expected '") + word + "'");
  }
  std::string keyword(const char* what) {
    if (done() || tokens_[pos_].quoted) fail(std::string("expected ") + what);
    return lower(tokens_[pos_++].text);
  }
  std::string quoted(const char* what) {
    if (done() || !tokens_[pos_].quoted) fail(std::string("expected ") + what + " in quotes");
    return tokens_[pos_++].text;
  }
  double number(const char* what) {
    if (done() || tokens_[pos_].quoted) fail(std::string("expected ") + what);
    const std::string& t = tokens_[pos_].text;
    double v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
      fail(std::string("expected ") + what + ", got '" + t + "'");
    ++pos_;
    return v;
  }
  bool next_is_number() const {
    if (done() || tokens_[pos_].quoted) return false;
    const std::string& t = tokens_[pos_].text;
    double v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && ptr == t.data() + t.size();
  }
  // "X Y Z X Y Z ...": points until the next word.
  Polyline points(const char* what) {
    Polyline out;
    while (next_is_number()) {
      Point3 p;
      for (auto& c : p) c = number(what);
      out.push_back(p);
    }
    if (out.size() < 2) fail(std::string("expected two or more points (X Y Z each) for the ") + what);
    return out;
  }
  int id(const char* what) {
    if (!next_is_integer()) fail(std::string("expected the ") + what + " ID");
    int v = integer();
    if (v <= 0) fail("IDs start at 1");
    return v;
  }
  bool next_is_integer() const {
    if (done() || tokens_[pos_].quoted) return false;
    const std::string& t = tokens_[pos_].text;
    int v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && ptr == t.data() + t.size();
  }
  int integer() {
    int v = 0;
    const std::string& t = tokens_[pos_].text;
    std::from_chars(t.data(), t.data() + t.size(), v);
    ++pos_;
    return v;
  }
  void finish() {
    if (!done()) fail("unexpected '" + tokens_[pos_].text + "'");
  }
  [[noreturn]] void fail(const std::string& what) const {
    std::string near = done() ? "at the end of the line" : "at '" + tokens_[pos_].text + "'";
    throw CommandError(what + " " + near);
  }

  VolumeSelection volumes() {
    VolumeSelection sel;
    if (accept("all")) return sel;
    if (!next_is_integer()) fail("expected volume IDs or 'all'");
    while (next_is_integer()) {
      int first = integer();
      if (first <= 0) fail("volume IDs start at 1");
      if (accept("to")) {
        if (!next_is_integer()) fail("expected the last ID of the range");
        int last = integer();
        if (last < first || last - first > 100000) fail("bad range");
        for (int id = first; id <= last; ++id) sel.ids.push_back(id);
      } else {
        sel.ids.push_back(first);
      }
    }
    return sel;
  }

 private:
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

Command parse_webcut_tool(Parser& p, const VolumeSelection& volumes) {
  if (p.accept("sheet")) {
    if (p.accept("extended")) {
      p.expect("from");
      p.expect("surface");
      WebcutExtendCommand cmd{volumes, p.id("surface")};
      p.finish();
      return cmd;
    }
    if (p.accept("swept")) {
      p.expect("from");
      if (p.accept("circle")) {
        WebcutSweepCircleCommand cmd{volumes, {}, {}, 0, {}};
        p.expect("centre");
        for (auto& c : cmd.centre) c = p.number("the centre X Y Z");
        p.expect("axis");
        for (auto& c : cmd.axis) c = p.number("the axis AX AY AZ");
        p.expect("radius");
        cmd.radius = p.number("the radius");
        if (!(cmd.radius > 0)) p.fail("the radius must be positive");
        p.expect("along");
        for (auto& c : cmd.direction) c = p.number("the direction DX DY DZ");
        p.finish();
        return cmd;
      }
      p.expect("polyline");
      WebcutSweepPolylineCommand cmd{volumes, p.points("polyline"), {}};
      p.expect("along");
      for (auto& c : cmd.direction) c = p.number("the direction DX DY DZ");
      p.finish();
      return cmd;
    }
    if (p.accept("revolved")) {
      p.expect("from");
      WebcutRevolveCommand cmd;
      cmd.volumes = volumes;
      if (p.accept("surface")) cmd.profile_is_surface = true;
      else p.expect("curve");
      cmd.profile = p.id(cmd.profile_is_surface ? "surface" : "curve");
      p.expect("about");
      p.expect("curve");
      cmd.axis_curve = p.id("axis curve");
      p.finish();
      return cmd;
    }
    p.fail("expected 'extended', 'swept' or 'revolved'");
  }
  if (p.accept("sweep")) {
    p.expect("surface");
    WebcutAlongCommand cmd{volumes, p.id("surface"), 0};
    p.expect("along");
    p.expect("curve");
    cmd.curve = p.id("curve");
    p.finish();
    return cmd;
  }
  if (p.accept("loop")) {
    p.expect("curve");
    WebcutLoopCommand cmd{volumes, {}};
    while (p.next_is_integer()) cmd.curves.push_back(p.id("curve"));
    if (cmd.curves.empty()) p.fail("expected the loop's curve IDs");
    p.finish();
    return cmd;
  }
  if (p.accept("loft")) {
    WebcutLoftCommand cmd{volumes, {}};
    while (p.accept("polyline")) cmd.sections.push_back(p.points("polyline"));
    if (cmd.sections.size() < 2) p.fail("expected two or more 'polyline X Y Z ...' sections");
    p.finish();
    return cmd;
  }
  p.fail("expected 'plane', 'sheet', 'sweep', 'loop' or 'loft'");
}

Command parse_webcut(Parser& p) {
  p.expect("volume");
  WebcutPlaneCommand cmd;
  cmd.volumes = p.volumes();
  p.expect("with");
  if (!p.accept("plane")) return parse_webcut_tool(p, cmd.volumes);
  if (p.accept("normal")) {
    for (auto& c : cmd.plane.normal) c = p.number("the normal's components NX NY NZ");
    p.expect("point");
    for (auto& c : cmd.plane.point) c = p.number("the point's coordinates PX PY PZ");
    if (std::hypot(cmd.plane.normal[0], cmd.plane.normal[1], cmd.plane.normal[2]) < 1e-12)
      throw CommandError("the plane's normal is zero");
  } else {
    std::string axis = p.keyword("xplane, yplane, zplane or normal");
    int k = axis == "xplane" ? 0 : axis == "yplane" ? 1 : axis == "zplane" ? 2 : -1;
    if (k < 0) throw CommandError("expected xplane, yplane, zplane or normal, got '" + axis + "'");
    cmd.plane.normal = {0, 0, 0};
    cmd.plane.normal[k] = 1;
    if (p.accept("offset")) cmd.plane.point[k] = p.number("the offset");
  }
  p.finish();
  return cmd;
}

}  // namespace

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", std::abs(v) < 1e-12 ? 0.0 : v);
  return text;
}

std::string join_ids(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) {
    if (!s.empty()) s += ' ';
    s += std::to_string(id);
  }
  return s;
}

std::string selection_text(const VolumeSelection& volumes) {
  return volumes.all() ? "all" : join_ids(volumes.ids);
}

bool is_blank_or_comment(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

Command parse_command(const std::string& line) {
  Parser p(tokenize(line));
  if (p.done()) throw CommandError("empty command");
  std::string verb = p.keyword("a command");
  if (verb == "import") {
    ImportCommand cmd{p.quoted("the file's path")};
    p.finish();
    return cmd;
  }
  if (verb == "brick") {
    BrickCommand cmd;
    p.expect("x");
    cmd.x = cmd.y = cmd.z = p.number("the width");
    if (p.accept("y")) {
      cmd.y = p.number("the depth");
      p.expect("z");
      cmd.z = p.number("the height");
    }
    p.finish();
    if (cmd.x <= 0 || cmd.y <= 0 || cmd.z <= 0) throw CommandError("brick sizes must be positive");
    return cmd;
  }
  if (verb == "webcut") return parse_webcut(p);
  if (verb == "imprint" || verb == "merge") {
    p.expect("volume");
    p.expect("all");
    p.finish();
    if (verb == "imprint") return ImprintCommand{};
    return MergeCommand{};
  }
  if (verb == "export") {
    std::string format = p.keyword("step or brep");
    if (format != "step" && format != "brep")
      throw CommandError("export writes step or brep, not '" + format + "'");
    ExportCommand cmd{format, p.quoted("the file's path")};
    p.finish();
    return cmd;
  }
  if (verb == "undo") {
    p.finish();
    return UndoCommand{};
  }
  if (verb == "redo") {
    p.finish();
    return RedoCommand{};
  }
  throw CommandError("unknown command '" + verb +
                     "' (known: import, brick, webcut, imprint, merge, export, undo, redo)");
}

}  // namespace hexpen::core
