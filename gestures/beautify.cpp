#include "gestures/beautify.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gestures/fit_circle.hpp"
#include "gestures/fit_ellipse.hpp"
#include "gestures/fit_line.hpp"
#include "gestures/laplacian_smooth.hpp"
#include "gestures/path_length.hpp"
#include "gestures/resample.hpp"

namespace hexpen::gestures {

std::string_view primitive_name(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Line: return "line";
    case PrimitiveKind::Polyline: return "polyline";
    case PrimitiveKind::Arc: return "arc";
    case PrimitiveKind::Circle: return "circle";
    case PrimitiveKind::Ellipse: return "ellipse";
    case PrimitiveKind::Spline: return "spline";
  }
  return "spline";
}

namespace {

// Pen-down and pen-up hooks: samples at the ends with under 20 % of the stroke's peak pressure.
Stroke2D trim_light_ends(const Stroke2D& s) {
  double peak = 0;
  for (const auto& p : s) peak = std::max(peak, p.pressure);
  if (peak <= 0) return s;
  std::size_t first = 0, last = s.size();
  while (first + 2 < last && s[first].pressure < 0.2 * peak) ++first;
  while (last > first + 2 && s[last - 1].pressure < 0.2 * peak) --last;
  return Stroke2D(s.begin() + first, s.begin() + last);
}

double turning_angle(const Stroke2D& s, std::size_t i, std::size_t w) {
  const auto& a = s[i - w];
  const auto& b = s[i];
  const auto& c = s[i + w];
  double a1 = std::atan2(b.y - a.y, b.x - a.x), a2 = std::atan2(c.y - b.y, c.x - b.x);
  double d = std::abs(a2 - a1);
  return d > std::numbers::pi ? 2 * std::numbers::pi - d : d;
}

std::vector<std::size_t> find_corners(const Stroke2D& s, double corner_rad) {
  const std::size_t w = 3;
  std::vector<std::size_t> corners;
  if (s.size() < 2 * w + 1) return corners;
  std::vector<double> angle(s.size(), 0);
  for (std::size_t i = w; i + w < s.size(); ++i) angle[i] = turning_angle(s, i, w);
  // Pen speed at each resampled point (equal spacing: speed ~ 1 / dt), where times are known.
  std::vector<double> dt(s.size(), 0);
  for (std::size_t i = 1; i < s.size(); ++i) dt[i] = s[i].t_ms - s[i - 1].t_ms;
  std::vector<double> sorted(dt.begin() + 1, dt.end());
  std::sort(sorted.begin(), sorted.end());
  const double median_dt = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  for (std::size_t i = w; i + w < s.size(); ++i) {
    if (angle[i] < angle[i - 1] || angle[i] < angle[i + 1]) continue;  // not a local peak
    const bool slow = median_dt > 0 && dt[i] > 1.8 * median_dt;
    if (angle[i] > corner_rad || (slow && angle[i] > 0.6 * corner_rad)) {
      if (!corners.empty() && i - corners.back() < 2 * w) {
        if (angle[i] > angle[corners.back()]) corners.back() = i;
        continue;
      }
      corners.push_back(i);
    }
  }
  return corners;
}

double sweep_angle(const Stroke2D& s, double cx, double cy) {
  double total = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    double a1 = std::atan2(s[i - 1].y - cy, s[i - 1].x - cx), a2 = std::atan2(s[i].y - cy, s[i].x - cx);
    double d = a2 - a1;
    while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    total += d;
  }
  return total;
}

// Whether a piece bends one way only (a bowed arm), not in an S: its farthest points either side
// of its chord, the nearer under `s_fraction` of the chord; and its net turning in radians.
struct Bow {
  bool one_way = true;
  double net_turning = 0;
};
Bow bow_of(const Stroke2D& piece, double s_fraction) {
  Bow b;
  const auto& p0 = piece.front();
  const double dx = piece.back().x - p0.x, dy = piece.back().y - p0.y, chord = std::hypot(dx, dy);
  if (chord <= 0) return b;
  double left = 0, right = 0;
  for (const auto& q : piece) {
    const double d = (dx * (q.y - p0.y) - dy * (q.x - p0.x)) / chord;
    left = std::max(left, d), right = std::max(right, -d);
  }
  b.one_way = std::min(left, right) <= s_fraction * chord;
  for (std::size_t i = 1; i + 1 < piece.size(); ++i) {
    const double ax = piece[i].x - piece[i - 1].x, ay = piece[i].y - piece[i - 1].y;
    const double bx = piece[i + 1].x - piece[i].x, by = piece[i + 1].y - piece[i].y;
    b.net_turning += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return b;
}

Primitive2D spline_of(const Stroke2D& s, double residual) {
  Primitive2D p;
  p.kind = PrimitiveKind::Spline;
  p.points = s;
  p.residual = residual;
  return p;
}

}  // namespace

PrimitiveKind seed_rule_classify(const Stroke2D& stroke) {
  const double length = path_length(stroke);
  if (stroke.size() < 2 || length <= 0) return PrimitiveKind::Line;
  const double ratio = std::hypot(stroke.back().x - stroke.front().x, stroke.back().y - stroke.front().y) / length;
  if (ratio > 0.99) return PrimitiveKind::Line;
  if (ratio < 0.06) return PrimitiveKind::Circle;
  return PrimitiveKind::Spline;
}

Primitive2D beautify(const Stroke2D& raw, const BeautifyOptions& opt) {
  Primitive2D out;
  if (raw.size() < 2 || path_length(raw) <= 0) {
    out.kind = PrimitiveKind::Line;
    if (!raw.empty()) out.points = {raw.front(), raw.front()};
    return out;
  }
  Stroke2D s = laplacian_smooth(resample(trim_light_ends(raw), opt.resample_points));
  auto corners = find_corners(s, opt.corner_angle_deg * std::numbers::pi / 180);
  // A corner this near an end is the pen landing or lifting (a hook), not a segment: cut it off.
  const double last_index = double(s.size() - 1);
  auto cut_back = [&] { s.resize(corners.back() + 1), corners.pop_back(); };
  auto cut_front = [&] {
    const std::size_t cut = corners.front();
    s.erase(s.begin(), s.begin() + long(cut));
    corners.erase(corners.begin());
    for (auto& c : corners) c -= cut;
  };
  if (!corners.empty() && last_index - double(corners.back()) < opt.hook_fraction * last_index) cut_back();
  if (!corners.empty() && double(corners.front()) < opt.hook_fraction * last_index) cut_front();
  // On a stroke that is otherwise one piece, a hook that turns sharply may be longer: a quick
  // hand flicks the pen on or off (an arrow's barbs, with corners between, are kept).
  const double n = double(s.size() - 1);
  auto long_hook = [&](std::size_t corner, double from_end) {
    const double turn = turning_angle(s, corner, 3) * 180 / std::numbers::pi;
    return (turn > opt.doubling_back_deg && from_end < opt.doubling_back_hook_fraction * n) ||
           (turn > opt.sharp_hook_deg && from_end < opt.sharp_hook_fraction * n);
  };
  if (corners.size() == 1 || corners.size() == 2) {
    const bool front = long_hook(corners.front(), double(corners.front()));
    const bool back = long_hook(corners.back(), n - double(corners.back()));
    if (corners.size() == 1 && front) cut_front();
    else if (corners.size() == 1 && back) cut_back();
    else if (corners.size() == 2 && front && back) cut_back(), cut_front();
  }
  const double length = path_length(s);
  const double gap = std::hypot(s.back().x - s.front().x, s.back().y - s.front().y) / length;

  const LineFit line = fit_line(s);
  const CircleFit circle = fit_circle(s);
  const double circle_res = circle.ok ? circle.rms / length : 1e9;
  // Closed: the ends meet, or the stroke goes (nearly) all the way round its fitted circle;
  // hand-drawn circles often overlap their start or stop a little short of it.
  const double sweep = circle.ok ? sweep_angle(s, circle.cx, circle.cy) : 0;
  const bool round = circle_res < opt.circle_tolerance;
  const double closed_sweep = opt.closed_sweep_deg * std::numbers::pi / 180;
  bool closed = gap < opt.closed_gap || (round && std::abs(sweep) > closed_sweep);
  // A round stroke may show a corner where an overlap or a pen-up hook turns; a polygon shows
  // two or more, unless it is very round.
  const bool no_polygon = corners.size() < 2 || circle_res < 0.5 * opt.circle_tolerance;
  if (closed && round && no_polygon) {
    out.kind = PrimitiveKind::Circle;
    out.cx = circle.cx, out.cy = circle.cy, out.radius = circle.radius;
    out.residual = circle_res;
    return out;
  }
  // The ellipse fit (costly: its RMS is sampled), for strokes that may be closed: a flat oval is
  // no circle, and one that stops a tenth of a turn short leaves a wide gap.
  const EllipseFit ellipse = closed || gap < 0.5 ? fit_ellipse(s) : EllipseFit{};
  const double ellipse_res = ellipse.ok ? ellipse.rms / length : 1e9;
  const bool oval = ellipse_res < opt.ellipse_tolerance;
  closed = closed || (oval && std::abs(sweep_angle(s, ellipse.cx, ellipse.cy)) > closed_sweep);
  if (closed) {
    // A flat oval's narrow ends may turn sharply enough to show as corners: two, when the
    // ellipse explains it closely.
    if (oval && (corners.size() < 2 || (corners.size() == 2 && ellipse_res < 0.5 * opt.ellipse_tolerance))) {
      // A hand-drawn circle comes out squashed by up to a third; only a flatter oval is meant
      // as an ellipse. The circle is the one of the same area, on the ellipse's centre.
      if (ellipse.b >= opt.circle_min_aspect * ellipse.a) {
        out.kind = PrimitiveKind::Circle;
        out.cx = ellipse.cx, out.cy = ellipse.cy, out.radius = std::sqrt(ellipse.a * ellipse.b);
        out.residual = ellipse_res;
        return out;
      }
      out.kind = PrimitiveKind::Ellipse;
      out.cx = ellipse.cx, out.cy = ellipse.cy, out.a = ellipse.a, out.b = ellipse.b;
      out.rotation = ellipse.rotation;
      out.residual = ellipse_res;
      return out;
    }
  }
  // A line: straight, or bowed the little that a hand-drawn line bows; or so straight that its
  // corners are the pen going back over it.
  const double line_res = line.rms / length;
  const bool shallow = std::abs(sweep) < opt.arc_min_sweep_deg * std::numbers::pi / 180;
  if (line_res < opt.line_tolerance || (corners.empty() && shallow && line_res < opt.bowed_line_tolerance)) {
    out.kind = PrimitiveKind::Line;
    // The fitted line over the points' extent along it, from the end drawn first.
    auto along = [&](const Point2& p) { return (p.x - line.px) * line.dx + (p.y - line.py) * line.dy; };
    double t0 = along(s.front()), t1 = t0;
    for (const auto& p : s) t0 = std::min(t0, along(p)), t1 = std::max(t1, along(p));
    if (along(s.front()) > along(s.back())) std::swap(t0, t1);
    out.points = {Point2{line.px + t0 * line.dx, line.py + t0 * line.dy, s.front().t_ms, s.front().pressure},
                  Point2{line.px + t1 * line.dx, line.py + t1 * line.dy, s.back().t_ms, s.back().pressure}};
    out.residual = line_res;
    return out;
  }
  if (corners.empty() && round && std::abs(sweep) < 2 * std::numbers::pi * 0.95) {
    out.kind = PrimitiveKind::Arc;
    out.cx = circle.cx, out.cy = circle.cy, out.radius = circle.radius;
    out.start_angle = std::atan2(s.front().y - circle.cy, s.front().x - circle.cx);
    out.end_angle = out.start_angle + sweep;
    out.residual = circle_res;
    return out;
  }
  // Without corners, a quick stroke's corner may still be a blunt one (below); else a spline.
  // Pieces between corners: a polyline when each is straight.
  std::vector<std::size_t> cuts = {0};
  cuts.insert(cuts.end(), corners.begin(), corners.end());
  cuts.push_back(s.size() - 1);
  // A blunter corner the first pass missed: where a piece strays farthest from its chord (5 % of
  // it or more), if the stroke turns there by `blunt_corner_angle_deg` and the turn is
  // concentrated (over twice the window it turns under 1.6 times as much; a smooth bend turns
  // twice as much, so the arms of a curly brace are not cut into segments).
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    const std::size_t i0 = cuts[k - 1], i1 = cuts[k];
    if (i1 < i0 + 8) continue;
    const double dx = s[i1].x - s[i0].x, dy = s[i1].y - s[i0].y, chord = std::hypot(dx, dy);
    if (chord <= 0) continue;
    std::size_t far = i0;
    double far_d = 0;
    for (std::size_t i = i0 + 4; i + 4 <= i1; ++i)
      if (const double d = std::abs(dx * (s[i].y - s[i0].y) - dy * (s[i].x - s[i0].x)) / chord; d > far_d) far_d = d, far = i;
    if (far == i0 || far_d < 0.05 * chord) continue;
    const double turn = turning_angle(s, far, 3);
    const bool concentrated = far >= i0 + 6 && far + 6 <= i1 && turning_angle(s, far, 6) < 1.6 * turn;
    if (turn > opt.blunt_corner_angle_deg * std::numbers::pi / 180 && concentrated)
      cuts.insert(cuts.begin() + long(k), far), --k;  // and look at the first half again
  }
  if (cuts.size() == 2) return spline_of(s, std::min(line_res, circle_res));
  double sum_sq = 0, worst = 0;
  bool bowed_arms = cuts.size() == 3;  // one corner, and both arms bowed one way, moderately
  std::size_t count = 0;
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    // Without the point next to each corner, which smoothing and the pen's turn round off.
    std::size_t first = cuts[k - 1] + (k > 1), last = cuts[k] - (k + 1 < cuts.size());
    if (last < first + 2) first = cuts[k - 1], last = cuts[k];
    Stroke2D piece(s.begin() + first, s.begin() + last + 1);
    const double piece_len = path_length(piece);
    const LineFit f = fit_line(piece);
    worst = std::max(worst, piece_len > 0 ? f.rms / piece_len : 0);
    if (bowed_arms) {
      const Bow bow = bow_of(piece, opt.s_curve_fraction);
      bowed_arms = bow.one_way && std::abs(bow.net_turning) < opt.bowed_arm_turn_deg * std::numbers::pi / 180;
    }
    sum_sq += f.rms * f.rms * piece.size();
    count += piece.size();
  }
  const double residual = std::sqrt(sum_sq / std::max<std::size_t>(count, 1)) / length;
  if (worst < opt.piece_tolerance || (bowed_arms && worst < opt.bowed_arm_tolerance)) {
    out.kind = PrimitiveKind::Polyline;
    for (std::size_t c : cuts) out.points.push_back(s[c]);
    out.residual = residual;
    return out;
  }
  return spline_of(s, residual);
}

}  // namespace hexpen::gestures
