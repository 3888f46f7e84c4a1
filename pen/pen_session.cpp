#include "pen/pen_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/command.hpp"
#include "core/pick.hpp"
#include "core/snap_line.hpp"
#include "core/tessellate.hpp"
#include "gestures/beautify.hpp"
#include "gestures/fit_circle.hpp"
#include "gestures/resample.hpp"
#include "gestures/stroke_role.hpp"

namespace hexpen::pen {
namespace {

constexpr int kRaysPerStroke = 48;
constexpr std::size_t kMaxSweepPoints = 24;
constexpr double kSnapAngleDeg = 5;  // a line this close to parallel or perpendicular to an edge is made exactly so
// Snapping distances in pixels at the stroke (seed 002's T_o and T_p, seed 000's vertex snap),
// so that snapping feels the same at any zoom.
constexpr double kOverlapPx = 6, kOffsetPx = 40, kVertexPx = 12;
// An ellipse drawn on the screen whose points, cast onto the model, fit a circle in the surface's
// plane to this RMS over the radius is a circle seen at an angle (the beautifier's own circle
// tolerance is 2 % of the length, about 13 % of the radius).
constexpr double kRoundOnModelRms = 0.06;

// Points along the beautified entity, in pixels, for casting onto the model.
gestures::Stroke2D entity_points(const gestures::Primitive2D& p, const gestures::Stroke2D& stroke) {
  using gestures::PrimitiveKind;
  gestures::Stroke2D path;
  switch (p.kind) {
    case PrimitiveKind::Line:
    case PrimitiveKind::Polyline:
      path = p.points;
      break;
    case PrimitiveKind::Arc:
    case PrimitiveKind::Circle: {
      const double a0 = p.kind == PrimitiveKind::Circle ? 0 : p.start_angle;
      const double a1 = p.kind == PrimitiveKind::Circle ? 2 * std::numbers::pi : p.end_angle;
      for (int i = 0; i <= 64; ++i) {
        const double a = a0 + (a1 - a0) * i / 64;
        path.push_back({p.cx + p.radius * std::cos(a), p.cy + p.radius * std::sin(a)});
      }
      break;
    }
    case PrimitiveKind::Ellipse:
      for (int i = 0; i <= 64; ++i) {
        const double a = 2 * std::numbers::pi * i / 64, x = p.a * std::cos(a), y = p.b * std::sin(a);
        path.push_back({p.cx + x * std::cos(p.rotation) - y * std::sin(p.rotation),
                        p.cy + x * std::sin(p.rotation) + y * std::cos(p.rotation)});
      }
      break;
    default:
      path = p.points.size() >= 2 ? p.points : stroke;
  }
  if (path.size() < 2) path = stroke;
  return gestures::resample(path, kRaysPerStroke);
}

}  // namespace

PenSession::PenSession(core::Session& session, Camera camera, Viewport viewport, gestures::Recogniser recogniser,
                       gestures::GestureBindings bindings)
    : session_(session),
      camera_(camera),
      viewport_(viewport),
      recogniser_(std::move(recogniser)),
      bindings_(std::move(bindings)) {}

const core::TriangleMesh& PenSession::triangles() {
  if (triangles_version_ != session_.history().size()) {
    triangles_ = core::tessellate(session_.model());
    triangles_version_ = session_.history().size();
  }
  return triangles_;
}

const core::SnapIndex& PenSession::snap_index() {
  if (!snap_index_ || snap_index_version_ != session_.history().size()) {
    snap_index_.emplace(session_.model());
    snap_index_version_ = session_.history().size();
  }
  return *snap_index_;
}

std::optional<core::CircleSnap> PenSession::snapped_circle(const core::Polyline& points, int surface,
                                                          double* rms_over_radius) {
  if (points.size() < 5) return std::nullopt;
  // The plane of the surface at the stroke's middle, through the points' centroid.
  const auto n3 = core::surface_normal_at(session_.model(), surface, points[points.size() / 2]);
  Eigen::Vector3d normal(n3[0], n3[1], n3[2]), origin = Eigen::Vector3d::Zero();
  if (normal.norm() < 1e-12) return std::nullopt;
  normal.normalize();
  for (const auto& p : points) origin += Eigen::Vector3d(p[0], p[1], p[2]);
  origin /= double(points.size());
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  gestures::Stroke2D flat;
  double off_plane = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - origin;
    flat.push_back({d.dot(u), d.dot(v)});
    off_plane = std::max(off_plane, std::abs(d.dot(normal)));
  }
  const auto fit = gestures::fit_circle(flat);
  if (!fit.ok || off_plane > 0.02 * fit.radius) return std::nullopt;  // not a flat circle
  if (rms_over_radius) *rms_over_radius = fit.rms / fit.radius;
  const Eigen::Vector3d centre = origin + fit.cx * u + fit.cy * v;
  const core::Circle3 drawn{{centre.x(), centre.y(), centre.z()}, {normal.x(), normal.y(), normal.z()}, fit.radius};
  return core::snap_circle(snap_index(), drawn, snap_tolerances(drawn.centre, {u.x(), u.y(), u.z()}), snapping_);
}

StrokeOutcome PenSession::handle(const gestures::MultiStroke& strokes, bool barrel) {
  const auto recognition = recogniser_.recognise(strokes);
  const auto role = gestures::decide_stroke_role(recognition, barrel, bindings_);
  StrokeOutcome outcome;
  outcome.gesture = recognition.name;
  outcome.score = recognition.score;
  outcome.message = role.reason;
  switch (role.kind) {
    case gestures::StrokeRole::Kind::Ignored:
      outcome.role = "ignored";
      return outcome;
    case gestures::StrokeRole::Kind::Geometry:
      if (strokes.empty() || strokes.front().size() < 2) {
        outcome.role = "ignored";
        outcome.message = "a stroke of fewer than two points";
        return outcome;
      }
      return geometry(strokes.front());
    case gestures::StrokeRole::Kind::Command:
      outcome.role = "command";
      outcome.action = std::string(gestures::action_name(role.action));
      return act(role.action, std::move(outcome));
  }
  return outcome;
}

StrokeOutcome PenSession::geometry(const gestures::Stroke2D& stroke) {
  StrokeOutcome outcome;
  outcome.role = "geometry";
  const auto primitive = gestures::beautify(stroke);
  outcome.primitive = std::string(gestures::primitive_name(primitive.kind));
  std::vector<std::pair<core::Point3, core::Point3>> rays;
  for (const auto& p : entity_points(primitive, stroke)) {
    const Ray r = camera_.ray_through(p.x, p.y, viewport_.width, viewport_.height);
    rays.push_back({{r.origin.x(), r.origin.y(), r.origin.z()}, {r.direction.x(), r.direction.y(), r.direction.z()}});
  }
  core::ProjectedStroke projected;
  try {
    projected = core::project_stroke(triangles(), rays);
  } catch (const core::ModelError& e) {
    outcome.role = "ignored";
    outcome.message = std::string("the stroke is off the model: ") + e.what();
    return outcome;
  }
  CurrentStroke current{projected.points, projected.surface,
                        core::volume_of_surface(session_.model(), projected.surface), std::nullopt};
  std::string snapped;
  // A beautified line is straight on the model too: its ends are enough to sweep, snapped to the
  // surface's edges (when snapping is on) and extended through the volume.
  if (primitive.kind == gestures::PrimitiveKind::Line && current.points.size() >= 2 && current.volume) {
    try {
      const auto& a = current.points.front();
      const auto& b = current.points.back();
      const auto tolerances =
          snap_tolerances({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}, {b[0] - a[0], b[1] - a[1], b[2] - a[2]});
      const auto snap = core::snap_line(session_.model(), current.surface, current.volume, a, b, tolerances,
                                        snapping_, snap_candidates_, &snap_index());
      current.points = {snap.a, snap.b};
      snapped = "; " + snap.decision;
    } catch (const core::ModelError& e) {
      current.points = {current.points.front(), current.points.back()};
      snapped = std::string("; not snapped: ") + e.what();
    }
  }
  // A circle or an arc cuts as the exact circle, snapped concentric to a circular curve near it
  // (an arc taken whole: the ring round the feature it was drawn at).
  // An ellipse on the screen is a circle on the model when it is round there (a circle seen at
  // an angle), or when the circle fitted to it is concentric with a circular curve (the user
  // circled a hole); otherwise it is kept as drawn.
  const bool ellipse = primitive.kind == gestures::PrimitiveKind::Ellipse;
  const bool round = ellipse || primitive.kind == gestures::PrimitiveKind::Circle || primitive.kind == gestures::PrimitiveKind::Arc;
  std::optional<core::CircleSnap> circle;
  std::string seen_as;
  if (round && current.volume) {
    try {
      double roundness = 0;
      circle = snapped_circle(current.points, current.surface, &roundness);
      if (ellipse) {
        if (circle && roundness <= kRoundOnModelRms) {
          seen_as = ", an ellipse on the screen, round on the model";
        } else if (circle && circle->alignment != "none") {
          seen_as = ", an ellipse taken for the circle it was drawn round";
        } else {
          circle.reset();
          snapped = "; an ellipse on the model too: kept as drawn";
        }
      }
    } catch (const core::ModelError& e) {  // no normal there: kept as drawn, and why
      snapped = std::string("; not snapped: ") + e.what();
    }
  }
  if (round && current.volume && snapped.empty()) {
    if (const auto& snap = circle) {
      current.circle = snap->circle;
      const Eigen::Vector3d c(snap->circle.centre[0], snap->circle.centre[1], snap->circle.centre[2]),
          n(snap->circle.axis[0], snap->circle.axis[1], snap->circle.axis[2]);
      const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
      current.points.clear();
      for (int i = 0; i <= 64; ++i) {
        const double t = 2 * std::numbers::pi * i / 64;
        const Eigen::Vector3d p = c + snap->circle.radius * (std::cos(t) * u + std::sin(t) * v);
        current.points.push_back({p.x(), p.y(), p.z()});
      }
      snapped = "; " + snap->decision + (primitive.kind == gestures::PrimitiveKind::Arc ? ", the arc taken whole" : "") + seen_as;
    } else {
      snapped = "; not snapped: the stroke does not lie in a plane";
    }
  }
  // A spline is laid on a curved model curve (a B-spline...) or touching site it was drawn along,
  // or made parallel to one drawn a little way off.
  if (primitive.kind == gestures::PrimitiveKind::Spline && current.volume && current.points.size() >= 2) {
    const auto& a = current.points.front();
    const auto& b = current.points.back();
    const auto& m = current.points[current.points.size() / 2];
    const auto snap = core::snap_spline(snap_index(), current.points, snap_tolerances(m, {b[0] - a[0], b[1] - a[1], b[2] - a[2]}),
                                        snapping_, snap_candidates_);
    current.points = snap.points;
    snapped = "; " + snap.decision;
  }
  stroke_ = current;
  pending_cut_.reset();
  outcome.surface = current.surface, outcome.volume = current.volume;
  outcome.message = outcome.primitive + " on surface " + std::to_string(current.surface) + " of volume " +
                    std::to_string(current.volume) + " (" + std::to_string(projected.missed) + " of " +
                    std::to_string(rays.size()) + " rays off the model)" + snapped;
  return outcome;
}

core::SnapTolerances PenSession::snap_tolerances(const core::Point3& at, const core::Point3& along) const {
  const double per_pixel = units_per_pixel(at, along);
  return {kSnapAngleDeg, kOverlapPx * per_pixel, kOffsetPx * per_pixel, kVertexPx * per_pixel};
}

double PenSession::units_per_pixel(const core::Point3& at, const core::Point3& along) const {
  const Eigen::Vector3d p(at[0], at[1], at[2]);
  Eigen::Vector3d d(along[0], along[1], along[2]);
  if (d.norm() == 0) return 0;
  d.normalize();
  const Eigen::Vector3d s0 = camera_.project(p, viewport_.width, viewport_.height),
                        s1 = camera_.project(p + d, viewport_.width, viewport_.height);
  const double pixels = std::hypot(s1.x() - s0.x(), s1.y() - s0.y());
  return pixels > 0 ? 1 / pixels : 0;
}

core::Point3 PenSession::sweep_direction() const {
  const auto& pts = stroke_->points;
  const auto n = core::surface_normal_at(session_.model(), stroke_->surface, pts[pts.size() / 2]);
  return {-n[0], -n[1], -n[2]};
}

std::optional<std::string> PenSession::sweep_command() const {
  if (!stroke_ || stroke_->points.size() < 2 || stroke_->volume == 0) return std::nullopt;
  const auto& pts = stroke_->points;
  const auto d = sweep_direction();
  const auto text = [](const core::Point3& p) {
    return core::number_text(p[0]) + " " + core::number_text(p[1]) + " " + core::number_text(p[2]);
  };
  if (const auto& c = stroke_->circle)
    return "webcut volume " + std::to_string(stroke_->volume) + " with sheet swept from circle centre " + text(c->centre) +
           " axis " + text(c->axis) + " radius " + core::number_text(c->radius) + " along " + text(d);
  std::string cmd = "webcut volume " + std::to_string(stroke_->volume) + " with sheet swept from polyline";
  const std::size_t step = std::max<std::size_t>(1, (pts.size() + kMaxSweepPoints - 1) / kMaxSweepPoints);
  for (std::size_t i = 0; i < pts.size(); i += step)
    for (double c : pts[i]) cmd += " " + core::number_text(c);
  if ((pts.size() - 1) % step != 0)
    for (double c : pts.back()) cmd += " " + core::number_text(c);
  cmd += " along " + core::number_text(d[0]) + " " + core::number_text(d[1]) + " " + core::number_text(d[2]);
  return cmd;
}

std::optional<PenSession::SheetPreview> PenSession::sheet_preview() const {
  if (!stroke_ || stroke_->points.size() < 2 || stroke_->volume == 0) return std::nullopt;
  const auto box = session_.model().summary().bbox;
  const Eigen::Vector3d lo(box[0], box[1], box[2]), hi(box[3], box[4], box[5]);
  const Eigen::Vector3d margin = 0.02 * (hi - lo) + Eigen::Vector3d::Constant(1e-6);
  // The stroke as the cut will use it, within the model's box (a snapped line runs far past it).
  SheetPreview sheet;
  for (std::size_t i = 1; i < stroke_->points.size(); ++i) {
    const auto& a = stroke_->points[i - 1];
    const auto& b = stroke_->points[i];
    const Eigen::Vector3d p(a[0], a[1], a[2]), d = Eigen::Vector3d(b[0], b[1], b[2]) - p;
    double t0 = 0, t1 = 1;  // Liang-Barsky against the box
    for (int k = 0; k < 3 && t0 <= t1; ++k) {
      const double l = lo[k] - margin[k], h = hi[k] + margin[k];
      if (std::abs(d[k]) < 1e-12) {
        if (p[k] < l || p[k] > h) t0 = 2;
        continue;
      }
      double u = (l - p[k]) / d[k], v = (h - p[k]) / d[k];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u), t1 = std::min(t1, v);
    }
    if (t0 > t1) continue;
    const Eigen::Vector3d q0 = p + t0 * d, q1 = p + t1 * d;
    if (sheet.path.empty()) sheet.path.push_back({q0.x(), q0.y(), q0.z()});
    sheet.path.push_back({q1.x(), q1.y(), q1.z()});
  }
  if (sheet.path.size() < 2) return std::nullopt;
  sheet.direction = sweep_direction();
  // As far along the direction as the box reaches from the stroke.
  const Eigen::Vector3d dir(sheet.direction[0], sheet.direction[1], sheet.direction[2]);
  const Eigen::Vector3d start(sheet.path.front()[0], sheet.path.front()[1], sheet.path.front()[2]);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    sheet.length = std::max(sheet.length, (corner - start).dot(dir));
  }
  return sheet;
}

StrokeOutcome PenSession::perform(gestures::GestureAction action) {
  StrokeOutcome outcome;
  outcome.role = "command";
  outcome.action = std::string(gestures::action_name(action));
  return act(action, std::move(outcome));
}

void PenSession::set_view(const Camera& camera, Viewport viewport) {
  camera_ = camera;
  viewport_ = viewport;
}

void PenSession::run(const std::string& command, StrokeOutcome& outcome) {
  const auto done = session_.execute(command);
  outcome.commands.push_back(done.text);
  outcome.message = done.message;
}

StrokeOutcome PenSession::act(gestures::GestureAction action, StrokeOutcome outcome) {
  using A = gestures::GestureAction;
  try {
    switch (action) {
      case A::Sweep:
        pending_cut_ = sweep_command();
        outcome.message = pending_cut_ ? "cutting sheet swept from the current stroke" : "no stroke to sweep";
        break;
      case A::Webcut:
      case A::Accept: {
        auto cut = pending_cut_ ? pending_cut_ : sweep_command();
        if (!cut) {
          outcome.message = "nothing to cut with: draw a stroke on the model first";
          break;
        }
        run(*cut, outcome);
        pending_cut_.reset(), stroke_.reset();
        break;
      }
      case A::Extend:
        if (!stroke_) {
          outcome.message = "nothing to extend: draw on the surface to extend first";
          break;
        }
        run("webcut volume all with sheet extended from surface " + std::to_string(stroke_->surface), outcome);
        pending_cut_.reset(), stroke_.reset();
        break;
      case A::Cancel:
        outcome.message = stroke_ || pending_cut_ ? "stroke and sheet dropped" : "nothing to cancel";
        pending_cut_.reset(), stroke_.reset();
        break;
      case A::Undo:
        run("undo", outcome);
        break;
      case A::Redo:
        run("redo", outcome);
        break;
      case A::ImprintMerge:
        run("imprint volume all", outcome);
        run("merge volume all", outcome);
        break;
      case A::Mesh: {
        mesh_ = core::mesh_model(session_.model(), {});
        char text[160];
        std::snprintf(text, sizeof text, "meshed: %zu hexes, scaled Jacobian min %.3f mean %.3f", mesh_->mesh.hexes.size(),
                      mesh_->quality.min, mesh_->quality.mean);
        outcome.message = text;
        break;
      }
      case A::ToggleSnapping:
        snapping_ = !snapping_;
        outcome.message = std::string("snapping ") + (snapping_ ? "on" : "off") +
                          " (lines align with straight curves, circles and arcs with circular ones, splines with curved ones)";
        break;
      case A::Offset:
      case A::Trim:
        outcome.role = "ignored";
        outcome.message = std::string(gestures::action_name(action)) + " is not built yet";
        break;
    }
  } catch (const core::CommandError& e) {
    outcome.message = e.what();
  } catch (const core::ModelError& e) {
    outcome.message = e.what();
  }
  return outcome;
}

Camera framed_model_view(const core::Model& model, const std::string& view, Viewport viewport) {
  const auto box = model.summary().bbox;
  return framed_view(view, {box[0], box[1], box[2]}, {box[3], box[4], box[5]},
                     double(viewport.width) / std::max(viewport.height, 1));
}

std::vector<CapturedGesture> captured_gestures(const std::vector<gestures::DrawnStroke>& strokes_mm,
                                               const input::TabletMapping& mapping) {
  std::vector<CapturedGesture> out;
  for (const auto& group : gestures::group_gesture_strokes(strokes_mm)) {
    CapturedGesture g{group.front(), group.size(), {}, strokes_mm[group.front()].barrel};
    for (auto i : group) {
      gestures::Stroke2D s;
      for (auto p : strokes_mm[i].points) {
        const auto px = mapping.map(p.x, p.y);
        p.x = px.x, p.y = px.y;
        s.push_back(p);
      }
      g.pixels.push_back(std::move(s));
    }
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace hexpen::pen
