#pragma once
// The pen session: what a stroke drawn on the model does. Strokes come in screen pixels with the
// barrel button's state; the gesture-or-geometry rule (gestures/stroke_role.hpp) decides.
//  - geometry: the stroke is beautified, its points cast through the camera onto the model, and
//    it becomes the current stroke on the surface under its midpoint (the target volume is the
//    one that surface bounds);
//  - gestures run their bound actions: sweep makes the current stroke into the cutting sheet
//    (swept along the surface's inward normal at the midpoint); webcut and accept cut with the
//    sheet (sweeping the current stroke first if there is no sheet yet, so a stroke followed by
//    an alpha cuts, as in the seeds); extend cuts with the surface under the current stroke,
//    extended; imprint-merge, undo, redo and mesh do what they say; cancel drops the stroke and
//    sheet. Every change to the model is a journal command executed by core::Session.
#include <optional>
#include <string>
#include <vector>

#include "core/ray_cast.hpp"
#include "core/session.hpp"
#include "core/snap_circle.hpp"
#include "core/snap_index.hpp"
#include "core/snap_line.hpp"
#include "core/snap_spline.hpp"
#include "core/sweep_mesher.hpp"
#include "core/triangle_mesh.hpp"
#include "gestures/gesture_bindings.hpp"
#include "gestures/recogniser.hpp"
#include "gestures/stroke2d.hpp"
#include "gestures/stroke_role.hpp"
#include "input/tablet_mapping.hpp"
#include "pen/camera.hpp"

namespace hexpen::pen {

struct Viewport {
  int width = 1200, height = 900;
};

// What one gesture or stroke did, for the log, the HUD and `hexpen session --json`.
struct StrokeOutcome {
  std::string role;                   // "geometry", "command" or "ignored"
  std::string gesture, action;        // recognised gesture and its action, when a command
  double score = 0;
  std::string primitive;              // geometry: line, polyline, arc, circle, ellipse, spline
  int surface = 0, volume = 0;        // geometry: where it lies
  std::vector<std::string> commands;  // journal commands executed
  std::string message;                // one line: what happened, or why nothing did
};

class PenSession {
 public:
  PenSession(core::Session& session, Camera camera, Viewport viewport, gestures::Recogniser recogniser,
             gestures::GestureBindings bindings);

  // One gesture or geometry stroke (several strokes for a multistroke gesture), in pixels.
  StrokeOutcome handle(const gestures::MultiStroke& strokes, bool barrel);

  // A keyboard shortcut or menu entry: the same as drawing the action's gesture.
  StrokeOutcome perform(gestures::GestureAction action);
  // The viewer orbits, pans, zooms and resizes: strokes are cast through the new view.
  void set_view(const Camera& camera, Viewport viewport);

  const Camera& camera() const { return camera_; }
  const Viewport& viewport() const { return viewport_; }
  const core::Session& session() const { return session_; }
  // The current stroke on the model (beautified, snapped), if any.
  const core::Polyline* current_stroke() const { return stroke_ ? &stroke_->points : nullptr; }
  // The command a webcut or accept would run now: the swept sheet, or the current stroke swept.
  std::optional<std::string> cut_command() const { return pending_cut_ ? pending_cut_ : sweep_command(); }
  // The sheet that command sweeps, for the preview: `path` (the stroke within the model's box)
  // moved along `direction` by `length` (as far as the box reaches; the cut trims it to the volume).
  struct SheetPreview {
    core::Polyline path;
    core::Point3 direction{};
    double length = 0;
  };
  std::optional<SheetPreview> sheet_preview() const;
  bool snapping() const { return snapping_; }
  // Curves strokes also snap to, besides the model's: the viewer gives the medial touching
  // curves of the ideal cutting positions it shows (lines snap to their chords, splines to them).
  void set_snap_candidates(std::vector<core::SnapCandidate> candidates) { snap_candidates_ = std::move(candidates); }
  // The journal command the sheet would cut with, if there is one.
  const std::optional<std::string>& pending_cut() const { return pending_cut_; }
  const std::optional<core::MeshResult>& last_mesh() const { return mesh_; }

 private:
  struct CurrentStroke {
    core::Polyline points;  // on the model
    int surface = 0, volume = 0;
    std::optional<core::Circle3> circle;  // a circle or arc: the exact circle the cut sweeps
  };
  StrokeOutcome geometry(const gestures::Stroke2D& stroke);
  StrokeOutcome act(gestures::GestureAction action, StrokeOutcome outcome);
  void run(const std::string& command, StrokeOutcome& outcome);
  std::optional<std::string> sweep_command() const;
  core::Point3 sweep_direction() const;  // into the volume at the stroke's midpoint
  // Model units per screen pixel at `at` along `along`: snapping's pixel tolerances there.
  double units_per_pixel(const core::Point3& at, const core::Point3& along) const;
  // Snapping's tolerances there, from their pixel sizes.
  core::SnapTolerances snap_tolerances(const core::Point3& at, const core::Point3& along) const;
  const core::TriangleMesh& triangles();
  const core::SnapIndex& snap_index();
  // A circle or arc: the circle through the points on the model, snapped; nullopt when the
  // points do not lie in a plane. `rms_over_radius`, when given, gets how round they are there.
  std::optional<core::CircleSnap> snapped_circle(const core::Polyline& points, int surface,
                                                 double* rms_over_radius = nullptr);

  core::Session& session_;
  Camera camera_;
  Viewport viewport_;
  gestures::Recogniser recogniser_;
  gestures::GestureBindings bindings_;
  std::optional<CurrentStroke> stroke_;
  std::optional<std::string> pending_cut_;
  std::optional<core::MeshResult> mesh_;
  bool snapping_ = true;
  std::vector<core::SnapCandidate> snap_candidates_;
  core::TriangleMesh triangles_;
  std::size_t triangles_version_ = std::size_t(-1);  // history size the triangles were made at
  std::optional<core::SnapIndex> snap_index_;
  std::size_t snap_index_version_ = std::size_t(-1);
};

// The camera a session starts with: the named view (pen/camera.hpp) framing the whole model.
Camera framed_model_view(const core::Model& model, const std::string& view, Viewport viewport);

// A capture's strokes (tablet mm) as the session's gestures: grouped into multistroke gestures
// by the rule of gestures/stroke_role.hpp and mapped onto the window.
struct CapturedGesture {
  std::size_t first_stroke = 0, strokes = 0;
  gestures::MultiStroke pixels;
  bool barrel = false;
};
std::vector<CapturedGesture> captured_gestures(const std::vector<gestures::DrawnStroke>& strokes_mm,
                                               const input::TabletMapping& mapping);

}  // namespace hexpen::pen
