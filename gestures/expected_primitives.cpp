#include "gestures/expected_primitives.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "gestures/primitive2d.hpp"
#include "gestures/stroke_dataset.hpp"

namespace hexpen::gestures {
namespace {

bool is_primitive_name(const std::string& name) {
  for (auto kind : {PrimitiveKind::Line, PrimitiveKind::Polyline, PrimitiveKind::Arc, PrimitiveKind::Circle,
                    PrimitiveKind::Ellipse, PrimitiveKind::Spline})
    if (primitive_name(kind) == name) return true;
  return false;
}

}  // namespace

ExpectedPrimitives ExpectedPrimitives::read(std::istream& in, const std::string& source) {
  ExpectedPrimitives out;
  std::string row;
  for (int line = 1; std::getline(in, row); ++line) {
    if (!row.empty() && row.back() == '\r') row.pop_back();
    if (row.empty() || row[0] == '#') continue;
    const auto where = source + ":" + std::to_string(line);
    const auto tab = row.find('\t');
    if (tab == std::string::npos || tab == 0 || tab + 1 == row.size())
      throw DatasetError(where + ": expected 'class<TAB>primitive[+primitive...]'");
    const std::string label = row.substr(0, tab);
    Expectation e;
    e.text = row.substr(tab + 1);
    std::stringstream parts(e.text);
    for (std::string p; std::getline(parts, p, '+');) {
      if (!is_primitive_name(p))
        throw DatasetError(where + ": '" + p + "' is no primitive (line, polyline, arc, circle, ellipse, spline)");
      e.primitives.push_back(p);
    }
    if (e.primitives.empty()) throw DatasetError(where + ": no primitive given for class '" + label + "'");
    std::sort(e.primitives.begin(), e.primitives.end());
    if (!out.by_class_.emplace(label, std::move(e)).second)
      throw DatasetError(where + ": class '" + label + "' is listed twice");
  }
  return out;
}

ExpectedPrimitives ExpectedPrimitives::read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DatasetError(path + ": cannot open");
  return read(in, path);
}

std::optional<bool> ExpectedPrimitives::matches(const std::string& label,
                                                const std::vector<std::string>& primitives) const {
  const auto it = by_class_.find(label);
  if (it == by_class_.end()) return std::nullopt;
  const auto& want = it->second.primitives;
  if (primitives.empty()) return false;
  if (want.size() == 1)
    return std::all_of(primitives.begin(), primitives.end(), [&](const std::string& p) { return p == want[0]; });
  auto got = primitives;
  std::sort(got.begin(), got.end());
  return got == want;
}

std::string ExpectedPrimitives::expected(const std::string& label) const {
  const auto it = by_class_.find(label);
  return it == by_class_.end() ? std::string() : it->second.text;
}

}  // namespace hexpen::gestures
