#include "gestures/stroke_dataset.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hexpen::gestures {
namespace {

bool parse_double(std::string_view text, double& out) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && !text.empty();
}

// "x,y,t" (t may be absent: "x,y").
bool parse_point(std::string_view word, Point2& p) {
  auto c1 = word.find(',');
  if (c1 == std::string_view::npos) return false;
  auto c2 = word.find(',', c1 + 1);
  std::string_view xs = word.substr(0, c1);
  std::string_view ys = word.substr(c1 + 1, c2 == std::string_view::npos ? std::string_view::npos
                                                                         : c2 - c1 - 1);
  if (!parse_double(xs, p.x) || !parse_double(ys, p.y)) return false;
  if (c2 != std::string_view::npos && !parse_double(word.substr(c2 + 1), p.t_ms)) return false;
  return true;
}

}  // namespace

std::vector<LabelledSample> read_stroke_dataset(std::istream& in, const std::string& source_name) {
  std::vector<LabelledSample> samples;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](const std::string& what) {
      throw DatasetError(source_name + ":" + std::to_string(line_no) + ": " + what);
    };
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
    if (fields.size() != 5) fail("expected 5 tab-separated fields, got " + std::to_string(fields.size()));
    LabelledSample s{fields[0], fields[1], fields[2], fields[3], {}, line_no};
    if (s.label.empty()) fail("empty class label");
    Stroke2D stroke;
    std::istringstream points(fields[4]);
    for (std::string word; points >> word;) {
      if (word == "|") {
        if (stroke.empty()) fail("empty stroke before '|'");
        s.strokes.push_back(std::move(stroke));
        stroke.clear();
        continue;
      }
      Point2 p;
      if (!parse_point(word, p)) fail("bad point '" + word + "' (expected x,y,t)");
      stroke.push_back(p);
    }
    if (stroke.empty()) fail("sample has no points or ends with '|'");
    s.strokes.push_back(std::move(stroke));
    samples.push_back(std::move(s));
  }
  return samples;
}

std::vector<LabelledSample> read_stroke_dataset_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DatasetError(path + ": cannot open: " + std::strerror(errno));
  return read_stroke_dataset(in, path);
}

}  // namespace hexpen::gestures
