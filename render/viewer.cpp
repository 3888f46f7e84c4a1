#include "render/viewer.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "core/cut_suggestions.hpp"
#include "core/hex_quality.hpp"
#include "core/sweep_mesher.hpp"
#include "core/tessellate.hpp"
#include "input/tablet_mapping.hpp"
#include "pen/pick_entity.hpp"
#include "pen/pointer_strokes.hpp"
#include "render/flat_painter.hpp"
#include "render/gl_context.hpp"
#include "render/hud.hpp"
#include "render/scene_painter.hpp"
#include "render/image.hpp"

namespace hexpen::render {
namespace {

using Clock = std::chrono::steady_clock;
using gestures::GestureAction;

constexpr std::pair<double, double> kDefaultTabletMm{216, 135};  // a medium tablet's active area

enum class Navigation { None, Orbit, Pan, Zoom };

std::string verdict_text(const core::SweepVerdict& v) {
  std::string t = "volume " + std::to_string(v.volume_id) + ": ";
  if (!v.sweepable) return t + "not sweepable: " + v.reason;
  // "surface 3" or, many-to-one, "surfaces 3, 7".
  auto surfaces = [](const std::vector<int>& ids) {
    std::string s = ids.size() == 1 ? "surface " : "surfaces ";
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
    return s;
  };
  return t + v.scheme + " from " + surfaces(v.source_surfaces) + " to " + surfaces(v.target_surfaces);
}

class Viewer {
 public:
  Viewer(core::Session& session, gestures::Recogniser recogniser, gestures::GestureBindings bindings,
         input::PenSource* pen, std::pair<double, double> tablet_area_mm, const ViewerOptions& options)
      : options_(options),
        context_(options.width, options.height, options.visible),
        session_(session),
        pen_session_(session, pen::framed_model_view(session.model(), options.view, {options.width, options.height}),
                     {options.width, options.height}, std::move(recogniser), std::move(bindings)),
        camera_(pen_session_.camera()),
        source_(pen),
        show_medial_(options.medial),
        show_cuts_(options.cuts),
        tablet_mm_(tablet_area_mm.first > 0 && tablet_area_mm.second > 0 ? tablet_area_mm : kDefaultTabletMm) {
    GLFWwindow* w = context_.window();
    glfwSetWindowUserPointer(w, this);
    // Ours first: the HUD chains to them.
    glfwSetMouseButtonCallback(w, [](GLFWwindow* w, int b, int a, int m) { self(w).mouse_button(b, a, m); });
    glfwSetCursorPosCallback(w, [](GLFWwindow* w, double x, double y) { self(w).cursor(x, y); });
    glfwSetScrollCallback(w, [](GLFWwindow* w, double, double dy) { self(w).scroll(dy); });
    glfwSetKeyCallback(w, [](GLFWwindow* w, int k, int, int a, int m) { self(w).key(k, a, m); });
    glfwSwapInterval(options.vsync ? 1 : 0);
    if (options.hud) hud_ = std::make_unique<Hud>(w);
    flat_ = std::make_unique<FlatPainter>();
    state_.input = pen ? pen->describe() : "mouse";
    state_.message = "draw on the model; gestures with the barrel button or the right mouse button";
  }

  ViewerReport run() {
    const auto start = Clock::now();
    std::vector<double> frame_ms;
    bool last = false;
    while (!last) {
      const auto frame_start = Clock::now();
      glfwPollEvents();
      read_pen();
      while (auto ready = strokes_.take(now_ms())) handle(*ready);
      resize_if_needed();
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      last = glfwWindowShouldClose(context_.window()) ||
             (options_.max_frames > 0 && report_.frames + 1 >= options_.max_frames) ||
             (options_.max_seconds > 0 && elapsed >= options_.max_seconds) ||
             (options_.exit_after_replay && source_ended_ && !strokes_.pressed() && strokes_.ink().empty());
      if (scene_dirty_) rebuild_scene();
      draw();
      if (last && !options_.screenshot.empty()) write_png(read_framebuffer(fb_width_, fb_height_), options_.screenshot);
      glfwSwapBuffers(context_.window());
      glFinish();
      const auto drawn = Clock::now();
      for (const auto& arrival : undrawn_) {
        const double ms = std::chrono::duration<double, std::milli>(drawn - arrival.time).count();
        report_.ink_latency_ms_mean += ms;
        report_.ink_latency_ms_max = std::max(report_.ink_latency_ms_max, ms);
        if (report_.frames > arrival.frame + 1) ++report_.ink_frames_late;
      }
      report_.ink_samples += undrawn_.size();
      undrawn_.clear();
      frame_ms.push_back(std::chrono::duration<double, std::milli>(drawn - frame_start).count());
      state_.frame_ms = frame_ms.back();
      ++report_.frames;
    }
    if (report_.ink_samples) report_.ink_latency_ms_mean /= double(report_.ink_samples);
    if (!frame_ms.empty()) {
      double sum = 0;
      for (double m : frame_ms) sum += m;
      report_.frame_ms_mean = sum / double(frame_ms.size());
      std::sort(frame_ms.begin(), frame_ms.end());
      report_.frame_ms_p95 = frame_ms[std::min(frame_ms.size() - 1, std::size_t(0.95 * double(frame_ms.size())))];
      report_.frame_ms_max = frame_ms.back();
    }
    return report_;
  }

 private:
  struct Arrival {
    Clock::time_point time;
    int frame = 0;
  };

  static Viewer& self(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

  double now_ms() const { return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count(); }

  void inked_sample() { undrawn_.push_back({Clock::now(), report_.frames}); }

  void view_changed() {
    model_image_stale_ = true;
    camera_.aspect = double(width_) / std::max(height_, 1);
    pen_session_.set_view(camera_, {width_, height_});
  }

  void resize_if_needed() {
    int w = 0, h = 0;
    glfwGetWindowSize(context_.window(), &w, &h);
    glfwGetFramebufferSize(context_.window(), &fb_width_, &fb_height_);
    if (w > 0 && h > 0 && (w != width_ || h != height_)) {
      width_ = w, height_ = h;
      view_changed();
    }
  }

  // --- pointer input: the mouse ---
  void mouse_button(int button, int action, int mods) {
    // Where the cursor was when the button went down: events are handled after they happen, so
    // glfwGetCursorPos (which asks the X server now) could already be somewhere else.
    const double x = cursor_x_, y = cursor_y_;
    if (action == GLFW_RELEASE) {
      if (strokes_.pressed() && !pen_down_) strokes_.release(now_ms());
      navigation_ = Navigation::None;
      state_.mode = "";
      return;
    }
    if (hud_ && hud_->wants_pointer()) return;
    last_x_ = x, last_y_ = y;
    const bool shift = mods & GLFW_MOD_SHIFT;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
      navigation_ = shift ? Navigation::Pan : Navigation::Orbit;
      state_.mode = shift ? "pan" : "orbit";
    } else if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_CONTROL)) {
      pick(x, y);
    } else if (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_RIGHT) {
      const bool gesture = button == GLFW_MOUSE_BUTTON_RIGHT || shift;
      strokes_.press(x, y, 1.0, now_ms(), gesture);
      inked_sample();
      state_.mode = gesture ? "gesture (mouse)" : "draw (mouse)";
    }
  }

  void cursor(double x, double y) {
    cursor_x_ = x, cursor_y_ = y;
    if (strokes_.pressed() && !pen_down_) {
      strokes_.move(x, y, 1.0, now_ms());
      inked_sample();
    }
    navigate(x, y);
  }

  void navigate(double x, double y) {
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x, last_y_ = y;
    switch (navigation_) {
      case Navigation::None: return;
      case Navigation::Orbit: camera_.orbit(dx, dy); break;
      case Navigation::Pan: camera_.pan(dx, dy, height_); break;
      case Navigation::Zoom: camera_.zoom(std::pow(1.01, -dy)); break;
    }
    view_changed();
  }

  void scroll(double dy) {
    if (hud_ && hud_->wants_pointer()) return;
    camera_.zoom(std::pow(1.1, dy));
    view_changed();
  }

  void key(int key, int action, int mods) {
    if (action != GLFW_PRESS) return;
    if (hud_ && hud_->wants_keyboard()) return;
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    if (ctrl && key == GLFW_KEY_Z) perform(shift ? GestureAction::Redo : GestureAction::Undo);
    else if (ctrl && key == GLFW_KEY_Y) perform(GestureAction::Redo);
    else if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) perform(GestureAction::Accept);
    else if (key == GLFW_KEY_ESCAPE) perform(GestureAction::Cancel);
    else if (key == GLFW_KEY_I) perform(GestureAction::ImprintMerge);
    else if (key == GLFW_KEY_M) perform(GestureAction::Mesh);
    else if (key == GLFW_KEY_S) perform(GestureAction::ToggleSnapping);
    else if (key == GLFW_KEY_R) regions_ = !regions_, scene_dirty_ = true;
    else if (key == GLFW_KEY_H) show_mesh_ = !show_mesh_, scene_dirty_ = true;
    else if (key == GLFW_KEY_O) show_medial_ = !show_medial_, scene_dirty_ = true;
    else if (key == GLFW_KEY_C) show_cuts_ = !show_cuts_, scene_dirty_ = true;
    else if (key == GLFW_KEY_F) fit();
    else if (key == GLFW_KEY_Q) glfwSetWindowShouldClose(context_.window(), GLFW_TRUE);
  }

  // --- pointer input: the tablet ---
  void read_pen() {
    if (!source_ || source_ended_) return;
    samples_.clear();
    const auto status = source_->read(samples_, 0);
    const input::TabletMapping mapping(tablet_mm_.first, tablet_mm_.second, {0, 0, double(width_), double(height_)});
    for (const auto& s : samples_) pen_sample(s, mapping.map(s.x_mm, s.y_mm));
    if (status == input::PenSource::Status::Ended) {
      source_ended_ = true;
      if (pen_down_) pen_up();
      report_.source_end = source_->describe() + ": ended";
    }
  }

  void pen_sample(const input::PenSample& s, input::ScreenPoint p) {
    const double t = double(s.time_us) / 1000.0;
    const bool barrel1 = s.buttons & input::kBarrel1, barrel2 = s.buttons & input::kBarrel2;
    if (s.contact && !pen_down_) {
      pen_down_ = true;
      last_x_ = p.x, last_y_ = p.y;
      if (s.tool == input::Tool::Eraser) navigation_ = Navigation::Zoom, state_.mode = "zoom (eraser)";
      else if (barrel1 && barrel2) navigation_ = Navigation::Pan, state_.mode = "pan (pen)";
      else if (barrel2) navigation_ = Navigation::Orbit, state_.mode = "orbit (pen)";
      else {
        strokes_.press(p.x, p.y, s.pressure, t, barrel1);
        inked_sample();
        state_.mode = barrel1 ? "gesture (pen)" : "draw (pen)";
      }
    } else if (s.contact) {
      if (navigation_ != Navigation::None) {
        navigate(p.x, p.y);
      } else {
        if (barrel1) strokes_.hold_barrel();
        strokes_.move(p.x, p.y, s.pressure, t);
        inked_sample();
      }
    } else if (pen_down_) {
      pen_up();
    }
  }

  void pen_up() {
    pen_down_ = false;
    if (navigation_ == Navigation::None) strokes_.release(now_ms());
    navigation_ = Navigation::None;
    state_.mode = "";
  }

  // --- what strokes, keys and buttons do ---
  void handle(const pen::ReadyStrokes& ready) { record(pen_session_.handle(ready.strokes, ready.barrel)); }
  void perform(GestureAction action) { record(pen_session_.perform(action)); }

  // The HUD's "cut here": the suggestion's best command, journalled like any other.
  void apply_cut(int index) {
    if (index < 0 || index >= int(cuts_.size()) || cuts_[index].commands.empty()) return;
    pen::StrokeOutcome o;
    o.role = "command", o.action = "ideal cut";
    try {
      const auto done = session_.execute(cuts_[index].commands.front());
      o.commands.push_back(done.text);
      o.message = done.message;
    } catch (const core::CommandError& e) {
      o.message = e.what();
    }
    record(o);
  }

  // The ideal cutting positions of the model, found again only when a command has changed it.
  void update_cut_suggestions() {
    if (cuts_history_ == session_.history().size()) return;
    cuts_.clear();
    cuts_history_ = session_.history().size();
    try {
      for (int id : session_.model().volume_ids())
        for (auto& c : core::suggest_cuts(session_.model(), core::medial_object(session_.model(), id)))
          cuts_.push_back(std::move(c));
    } catch (const core::ModelError& e) {
      state_.message = std::string("no ideal cutting positions: ") + e.what();
    }
    state_.cut_suggestions.clear(), state_.cut_commands.clear();
    for (const auto& c : cuts_) {
      std::string where = "volume " + std::to_string(c.volume_id) + (c.kind == "m_junction" ? " at" : " between");
      for (const auto& s : c.sites) where += " " + s.entity;
      state_.cut_suggestions.push_back(where);
      state_.cut_commands.push_back(c.commands.empty() ? "" : c.commands.front());
    }
  }

  void record(const pen::StrokeOutcome& o) {
    if (o.role == "command")
      state_.last_gesture = (o.gesture.empty() ? std::string("key") : o.gesture) + " -> " + o.action;
    state_.message = o.message;
    report_.outcomes.push_back(o);
    if (o.action == "mesh" && pen_session_.last_mesh()) show_mesh_ = true;
    scene_dirty_ = true;
  }

  // Ctrl + click: the vertex, curve or surface under the pointer, by ID, highlighted.
  void pick(double x, double y) {
    const auto picked = pen::pick_entity(pickable_, camera_, width_, height_, x, y);
    picked_ = picked ? std::optional<pen::PickedEntity>(*picked) : std::nullopt;
    state_.picked = picked ? picked->kind + " " + std::to_string(picked->id) : "nothing";
    report_.picks.push_back(state_.picked);
    scene_dirty_ = true;
  }

  void highlight_pick(Scene& scene) const {
    if (!picked_) return;
    constexpr Colour kPicked{1.0f, 0.85f, 0.0f};
    if (picked_->kind == "curve")
      for (const auto& c : pickable_.curves)
        if (c.curve_id == picked_->id) scene.top_lines.push_back({c.points, kPicked});
    if (picked_->kind == "vertex")
      for (const auto& v : pickable_.vertices)
        if (v.vertex_id == picked_->id) {
          const float r = float(0.01 * camera_.distance);
          const auto& p = v.point;
          for (int k = 0; k < 3; ++k) {
            auto a = p, b = p;
            a[k] -= r, b[k] += r;
            scene.top_lines.push_back({{a, b}, kPicked});
          }
        }
    if (picked_->kind == "surface")
      for (std::size_t t = 0; t < scene.triangles.triangle_surface.size() && t < scene.triangle_colours.size(); ++t)
        if (scene.triangles.triangle_surface[t] == picked_->id) scene.triangle_colours[t] = kPicked;
  }

  void fit() {
    const auto box = session_.model().summary().bbox;
    camera_.fit({box[0], box[1], box[2]}, {box[3], box[4], box[5]});
    view_changed();
  }

  void rebuild_scene() {
    scene_dirty_ = false;
    const core::Model* shown = &session_.model();
    std::optional<core::Model> preview;
    state_.previewing = false;
    if (regions_)
      if (const auto cut = pen_session_.cut_command()) {
        try {
          preview = session_.preview(*cut);
          shown = &*preview;
          state_.previewing = true;
        } catch (const core::CommandError& e) {
          state_.message += std::string(" (the cut cannot be previewed: ") + e.what() + ")";
        }
      }
    Scene scene;
    const auto& mesh = pen_session_.last_mesh();
    if (show_medial_) {
      try {
        scene = medial_scene(*shown);
      } catch (const core::ModelError& e) {
        state_.message = std::string("no medial object: ") + e.what();
        show_medial_ = false;
      }
    }
    if (show_medial_) {
      // the medial object, made above
    } else if (show_mesh_ && mesh) {
      scene = mesh_scene(mesh->mesh, mesh->scaled_jacobian);
    } else {
      scene = regions_ ? region_scene(*shown) : model_scene(core::tessellate(*shown));
    }
    pickable_ = (show_mesh_ && mesh) || show_medial_ ? core::tessellate(*shown) : scene.triangles;
    if (show_cuts_) {
      update_cut_suggestions();
      add_cut_suggestions(cuts_, scene);
    }
    // Strokes snap to the touching sites shown, as to the model's curves.
    std::vector<core::SnapCandidate> touching;
    if (show_cuts_)
      for (const auto& c : cuts_)
        for (const auto& site : c.sites)
          if (site.points.size() >= 2)
            touching.push_back({"the touching site on " + site.entity, site.points.front(), site.points.back(), site.points});
    pen_session_.set_snap_candidates(std::move(touching));
    report_.cut_suggestions = show_cuts_ ? cuts_.size() : 0;
    state_.cuts = show_cuts_;
    highlight_pick(scene);
    add_pen_state(pen_session_, scene);
    report_.triangles = scene.triangles.triangles.size();
    painter_ = std::make_unique<ScenePainter>(scene);
    model_image_stale_ = true;

    state_.verdicts.clear();
    for (int id : shown->volume_ids()) state_.verdicts.push_back(verdict_text(core::sweep_verdict(*shown, id)));
    state_.log = session_.history();
    state_.can_undo = session_.can_undo(), state_.can_redo = session_.can_redo();
    state_.snapping = pen_session_.snapping(), state_.regions = regions_, state_.showing_mesh = show_mesh_ && mesh;
    state_.medial = show_medial_;
    if (mesh) {
      // Where the worst hex is, so that the user knows where to look (or to cut otherwise).
      const auto worst = core::worst_hex(mesh->mesh, mesh->scaled_jacobian);
      char text[200];
      std::snprintf(text, sizeof text, "%zu hexes; scaled Jacobian min %.3f (volume %d, at %.3g %.3g %.3g), mean %.3f",
                    mesh->mesh.hexes.size(), mesh->quality.min, worst.volume_id, worst.centre[0], worst.centre[1],
                    worst.centre[2], mesh->quality.mean);
      state_.mesh_summary = text;
      state_.histogram.assign(10, 0);
      for (double q : mesh->scaled_jacobian) state_.histogram[std::size_t(std::clamp(q, 0.0, 0.999) * 10)] += 1;
    }
  }

  void draw() {
    // The model is drawn only when it or the view changed; other frames (ink, HUD) copy it. With
    // Mesa's software rasteriser a 100k-triangle model takes ~100 ms, the copy ~2 ms.
    if (!model_image_ || model_image_->width() != fb_width_ || model_image_->height() != fb_height_)
      model_image_ = std::make_unique<OffscreenTarget>(fb_width_, fb_height_), model_image_stale_ = true;
    if (model_image_stale_) {
      model_image_->bind();
      clear_for_scene();
      if (painter_) painter_->draw(camera_);
      model_image_stale_ = false;
    }
    model_image_->copy_to();
    ink_.clear();
    for (const auto* stroke : strokes_.ink()) {
      std::vector<InkPoint> points;
      for (const auto& p : *stroke) points.push_back({float(p.x), float(p.y), float(p.pressure)});
      append_ink_ribbon(points, {}, ink_);
    }
    flat_->draw(ink_, width_, height_);
    if (hud_) {
      switch (hud_->draw(state_)) {
        case HudRequest::None: break;
        case HudRequest::Undo: perform(GestureAction::Undo); break;
        case HudRequest::Redo: perform(GestureAction::Redo); break;
        case HudRequest::Accept: perform(GestureAction::Accept); break;
        case HudRequest::Cancel: perform(GestureAction::Cancel); break;
        case HudRequest::ImprintMerge: perform(GestureAction::ImprintMerge); break;
        case HudRequest::Mesh: perform(GestureAction::Mesh); break;
        case HudRequest::ToggleSnapping: perform(GestureAction::ToggleSnapping); break;
        case HudRequest::ToggleRegions: regions_ = !regions_, scene_dirty_ = true; break;
        case HudRequest::ToggleMesh: show_mesh_ = !show_mesh_, scene_dirty_ = true; break;
        case HudRequest::ToggleMedial: show_medial_ = !show_medial_, scene_dirty_ = true; break;
        case HudRequest::Fit: fit(); break;
        case HudRequest::ToggleCuts: show_cuts_ = !show_cuts_, scene_dirty_ = true; break;
        case HudRequest::ApplyCut: apply_cut(hud_->chosen_cut()); break;
      }
    }
  }

  ViewerOptions options_;
  GlContext context_;
  core::Session& session_;
  pen::PenSession pen_session_;
  pen::Camera camera_;
  input::PenSource* source_;
  bool show_medial_;
  bool show_cuts_;
  std::vector<core::CutSuggestion> cuts_;
  std::size_t cuts_history_ = std::size_t(-1);  // the journal's length when cuts_ was found
  std::pair<double, double> tablet_mm_;
  std::unique_ptr<Hud> hud_;
  std::unique_ptr<FlatPainter> flat_;
  std::unique_ptr<ScenePainter> painter_;
  std::unique_ptr<OffscreenTarget> model_image_;  // the model drawn once per change of it or the view
  bool model_image_stale_ = true;
  core::TriangleMesh pickable_;  // what Ctrl + click picks from: the model shown
  std::optional<pen::PickedEntity> picked_;
  pen::PointerStrokes strokes_;
  std::vector<input::PenSample> samples_;
  std::vector<FlatVertex> ink_;
  std::vector<Arrival> undrawn_;
  HudState state_;
  ViewerReport report_;
  Navigation navigation_ = Navigation::None;
  double last_x_ = 0, last_y_ = 0;      // the previous pointer position, for navigation drags
  double cursor_x_ = 0, cursor_y_ = 0;  // the mouse, as its motion events told
  int width_ = options_.width, height_ = options_.height, fb_width_ = options_.width, fb_height_ = options_.height;
  bool pen_down_ = false, source_ended_ = false, regions_ = true, show_mesh_ = false, scene_dirty_ = true;
};

}  // namespace

ViewerReport run_viewer(core::Session& session, gestures::Recogniser recogniser, gestures::GestureBindings bindings,
                        input::PenSource* pen, std::pair<double, double> tablet_area_mm, const ViewerOptions& options) {
  Viewer viewer(session, std::move(recogniser), std::move(bindings), pen, tablet_area_mm, options);
  return viewer.run();
}

}  // namespace hexpen::render
