#include "walkthrough/flow_editor.h"

#include "walkthrough/editor_frame.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/edit_gestures.h"
#include "core/error.h"
#include "core/field/field_picture.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "walkthrough/camera_controller.h"
#include "walkthrough/scene_renderer.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow {

namespace {

using Kind = EditorEvent::Kind;

/// The editor's tools (the "tool" panel's values).
enum class Tool {
  kScribble,
  kWhirl,
  kRadiant,
  kRect,
  kPolygon,
  kObstacle,
  kFreeze,
  kWater,
  kDelete
};
const std::vector<std::pair<Tool, const char*>> kTools = {
    {Tool::kScribble, "scribble"}, {Tool::kWhirl, "whirl"},     {Tool::kRadiant, "radiant"},
    {Tool::kRect, "rectangle"},    {Tool::kPolygon, "polygon"}, {Tool::kObstacle, "obstacle"},
    {Tool::kFreeze, "freeze"},     {Tool::kWater, "water"},     {Tool::kDelete, "delete"}};

enum class Overlay { kLic, kArrows, kParticles, kNone };
const std::vector<std::pair<Overlay, const char*>> kOverlays = {{Overlay::kLic, "lic"},
                                                                {Overlay::kArrows, "arrows"},
                                                                {Overlay::kParticles, "particles"},
                                                                {Overlay::kNone, "none"}};

template <class E>
std::optional<E> by_name(const std::vector<std::pair<E, const char*>>& list, const std::string& s) {
  for (const auto& [e, n] : list)
    if (s == n) return e;
  return std::nullopt;
}
template <class E>
const char* name_of(const std::vector<std::pair<E, const char*>>& list, E e) {
  for (const auto& [x, n] : list)
    if (x == e) return n;
  return "";
}

/// The masks over the painting (BGRA, painting-sized): outside the flow
/// regions darkened, water tinted blue, obstacles red, frozen water cyan.
cv::Mat mask_overlay(const EditView& v, bool show_water) {
  const cv::Size size = v.region.size();
  cv::Mat o(size, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  o.setTo(cv::Scalar(0, 0, 0, 120), v.region == 0);
  if (show_water) o.setTo(cv::Scalar(255, 140, 40, 70), v.water);
  o.setTo(cv::Scalar(40, 40, 230, 110), v.obstacles);
  if (!v.freeze.empty()) o.setTo(cv::Scalar(230, 220, 40, 110), v.freeze);
  return o;
}

class FlowEditor {
 public:
  FlowEditor(EditSession& session, const FlowEditorOptions& o, WindowBackend& win)
      : s_(session), o_(o), win_(win), rng_(o.seed), start_(std::chrono::steady_clock::now()) {
    painting_tex_.upload(s_.painting());
    request(true);
    fit_region();
  }
  ~FlowEditor() {
    if (pending_.valid()) pending_.wait();
    if (preparing_.valid()) preparing_.wait();
  }

  FlowEditorReport run() {
    while (!win_.should_close()) frame();
    if (pending_.valid()) pending_.wait();
    if (preparing_.valid()) preparing_.wait();
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    report_.field = shown_.field.field;
    return report_;
  }

 private:
  // ---- one frame -------------------------------------------------------------------------
  void frame() {
    const auto t0 = std::chrono::steady_clock::now();
    win_.poll();
    const std::vector<const EditorEvent*> events = events_at(o_.script, frame_);
    ptr_.begin_frame(win_, script_, events, [this](const Vec2& p) { return to_window(p); });
    const ImGuiIO& io = ImGui::GetIO();
    const bool canvas = !io.WantCaptureMouse || gesture_;
    for (const EditorEvent* e : events)
      if (e->kind == Kind::kPanel) panel(e->panel, e->value);
    if (!o_.bare) panels();
    canvas_input(canvas);
    for (const EditorEvent* e : events)
      if (e->kind == Kind::kKey) key(e->key, e->ctrl, e->shift);
    if (!script_ && !io.WantCaptureKeyboard) window_keys();
    request(false);
    collect();
    request_animation();
    collect_animation();
    advance_particles();
    draw_water();
    draw_canvas();
    present_editor_frame(win_, events, [this](const std::string& n) { note(n); });
    ++report_.frames;
    ++frame_;
    if (o_.max_frames > 0 && frame_ >= o_.max_frames) quit_ = true;
    if (quit_) {
      if (!o_.screenshot.empty())
        write_editor_screenshot(win_, o_.screenshot, [this](const std::string& n) { note(n); });
      win_.close();
    }
    win_.swap();
    report_.frame_seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ptr_.end_frame();
  }

  double now() const {
    if (script_) return frame_ / 30.0;  // scripted time: 30 frames a second
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  // ---- the view ---------------------------------------------------------------------------
  void fit() {
    const cv::Size w = win_.window_size();
    const cv::Mat& p = s_.painting();
    const double m = 16;
    scale_ = std::min((w.width - 2 * m) / p.cols, (w.height - 2 * m) / p.rows);
    scale_ = std::max(scale_, 1e-3);
    offset_ = {(w.width - scale_ * p.cols) / 2, (w.height - scale_ * p.rows) / 2};
  }
  /// The flow regions' box with a margin of a third of it round it.
  void fit_region() {
    const Rect& r = shown_.field_rect;
    const cv::Mat& p = s_.painting();
    const cv::Size w = win_.window_size();
    if (r.width <= 0 || r.height <= 0 || (r.width == p.cols && r.height == p.rows)) return fit();
    const double mx = r.width / 3.0, my = r.height / 3.0;
    const double x0 = std::max(0.0, r.x - mx), y0 = std::max(0.0, r.y - my);
    const double x1 = std::min<double>(p.cols, r.x + r.width + mx);
    const double y1 = std::min<double>(p.rows, r.y + r.height + my);
    scale_ = std::max(1e-3, std::min((w.width - 32) / (x1 - x0), (w.height - 32) / (y1 - y0)));
    offset_ = Vec2{w.width / 2.0, w.height / 2.0} - Vec2{(x0 + x1) / 2, (y0 + y1) / 2} * scale_;
  }
  Vec2 to_window(const Vec2& p) const { return offset_ + p * scale_; }
  Vec2 to_painting(const Vec2& w) const { return (w - offset_) / scale_; }
  void zoom(double notches, const Vec2& at) {
    const Vec2 p = to_painting(at);
    scale_ = std::clamp(scale_ * std::pow(1.15, notches), 0.05, 40.0);
    offset_ = at - p * scale_;
  }

  // ---- edits --------------------------------------------------------------------------------
  void note(const std::string& n) {
    status_ = n;
    report_.notes.push_back(n);
  }
  void edit(const std::string& label, const std::function<void(Project&)>& f) {
    const int before = s_.history().revision();
    s_.history().apply(label, f);
    if (s_.history().revision() != before) note(label);
  }

  /// The panels' actions, by name (the widgets and the script both come here).
  void panel(const std::string& name, const nlohmann::json& v) {
    auto need = [&](bool ok) {
      if (!ok) note("panel " + name + ": bad value " + v.dump());
      return ok;
    };
    if (name == "tool") {
      if (!need(v.is_string())) return;
      const auto t = by_name(kTools, v.get<std::string>());
      if (need(t.has_value())) set_tool(*t);
    } else if (name == "overlay") {
      if (!need(v.is_string())) return;
      const auto t = by_name(kOverlays, v.get<std::string>());
      if (need(t.has_value())) overlay_ = *t, overlay_dirty_ = true;
    } else if (name == "spin") {
      if (need(v == "clockwise" || v == "counterclockwise")) spin_ = v == "clockwise" ? 1 : -1;
    } else if (name == "brush_radius") {
      if (need(v.is_number() && v.get<double>() > 0 && v.get<double>() <= 500))
        brush_radius_ = v.get<double>();
    } else if (name == "scribble_radius") {
      if (need(v.is_number() && v.get<double>() > 0 && v.get<double>() <= 500))
        scribble_radius_ = v.get<double>();
    } else if (name == "erase") {
      if (need(v.is_boolean())) erase_ = v.get<bool>();
    } else if (name == "show_water") {
      if (need(v.is_boolean())) show_water_ = v.get<bool>(), overlay_dirty_ = true;
    } else if (name == "navier_stokes" || name == "tensor" || name == "laplacian" ||
               name == "auto_whirls") {
      if (!need(v.is_boolean())) return;
      const bool on = v.get<bool>();
      edit(name + (on ? " on" : " off"), [&](Project& p) {
        if (name == "navier_stokes") p.field.navier_stokes = on;
        if (name == "tensor") p.field.tensor_smoothing = on;
        if (name == "laplacian") p.field.laplacian_smoothing = on;
        if (name == "auto_whirls") p.field.whirls = on;
      });
    } else if (name == "speed") {
      if (!need(v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 20)) return;
      const double k = v.get<double>();
      edit("speed", [&](Project& p) { p.field.speed = k; });
    } else if (name == "play") {
      if (!need(v.is_boolean())) return;
      if (v.get<bool>() && !o_.animate) {
        note("no animation here");
        return;
      }
      playing_ = v.get<bool>();
      play_from_ = frame_;
    } else if (name == "undo") {
      if (s_.history().undo()) note("undone");
    } else if (name == "redo") {
      if (s_.history().redo()) note("redone");
    } else if (name == "save") {
      save();
    } else if (name == "quit") {
      quit_ = true;
    } else if (name == "fit") {
      fit();
    } else if (name == "fit_region") {
      fit_region();
    } else {
      note("no panel " + name);
    }
  }

  void set_tool(Tool t) {
    drop_gesture();
    tool_ = t;
  }

  void save() {
    try {
      s_.save();
      ++report_.saves;
      note("saved " + s_.path());
    } catch (const std::exception& e) {
      note(std::string("save failed: ") + e.what());
    }
  }

  void key(const std::string& k, bool ctrl, bool shift) {
    if (ctrl && (k == "z") && !shift) panel("undo", {});
    if (ctrl && ((k == "z" && shift) || k == "y")) panel("redo", {});
    if (ctrl && k == "s") panel("save", {});
    if (k == "escape") {
      if (gesture_ || !polygon_.empty())
        drop_gesture(), note("dropped");
      else if (!o_.headless)
        quit_ = true;
    }
    if (k == "enter" && tool_ == Tool::kPolygon) finish_polygon();
    if (k == "backspace" && !polygon_.empty()) polygon_.pop_back();
  }

  void window_keys() {
    const ImGuiIO& io = ImGui::GetIO();
    const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
    const std::pair<int, const char*> keys[] = {
        {GLFW_KEY_Z, "z"},           {GLFW_KEY_Y, "y"},         {GLFW_KEY_S, "s"},
        {GLFW_KEY_ESCAPE, "escape"}, {GLFW_KEY_ENTER, "enter"}, {GLFW_KEY_BACKSPACE, "backspace"}};
    for (const auto& [code, name] : keys)
      if (edges_.pressed(code, win_.key_down(code))) key(name, ctrl, shift);
  }

  // ---- gestures on the painting ---------------------------------------------------------------
  void drop_gesture() {
    gesture_ = false;
    grab_ = {};
    drag_.clear();
    polygon_.clear();
  }

  void canvas_input(bool canvas) {
    const bool pressed = ptr_.left && !ptr_.prev_left, released = !ptr_.left && ptr_.prev_left;
    const Vec2 p = to_painting(ptr_.mouse);
    // Right drag pans, the wheel zooms at the pointer.
    if (ptr_.right && ptr_.prev_right && canvas) offset_ += ptr_.mouse - last_mouse_;
    if (ptr_.wheel != 0 && canvas) zoom(ptr_.wheel, ptr_.mouse);
    last_mouse_ = ptr_.mouse;
    if (pressed && canvas) {
      // With the region tools, a press on a rectangle's corner or a
      // polygon's vertex drags it (released: one edit).
      if ((tool_ == Tool::kRect || tool_ == Tool::kPolygon) && polygon_.empty() &&
          grab_vertex(ptr_.mouse)) {
        gesture_ = true;
        drag_ = {{p, now()}};
        return;
      }
      if (tool_ == Tool::kPolygon) {
        if (polygon_.size() >= 3 && norm(p - polygon_.front()) * scale_ < 8)
          finish_polygon();
        else
          polygon_.push_back(clamp_to_painting(p));
        return;
      }
      if (tool_ == Tool::kDelete) {
        delete_at(p);
        return;
      }
      gesture_ = true;
      drag_ = {{p, now()}};
      return;
    }
    if (!gesture_) return;
    if ((ptr_.left || released) && norm(p - drag_.back().position) * scale_ >= 1)
      drag_.push_back({p, now()});
    if (released) finish_gesture();
  }

  Vec2 clamp_to_painting(const Vec2& p) const {
    const cv::Mat& im = s_.painting();
    return {std::clamp(p.x, 0.0, im.cols - 1.0), std::clamp(p.y, 0.0, im.rows - 1.0)};
  }

  /// The project with the gesture in progress applied (scribbles and whirls
  /// show live while they drag; the other tools when released).
  Project with_gesture() const {
    Project p = s_.history().project();
    if (!gesture_) return p;
    if (tool_ == Tool::kScribble)
      if (const auto sc = scribble_now()) p.scribbles.push_back(*sc);
    if (tool_ == Tool::kWhirl || tool_ == Tool::kRadiant) p.whirls.push_back(whirl_now());
    return p;
  }
  std::optional<Scribble> scribble_now() const {
    ScribbleGestureOptions g;
    g.radius = scribble_radius_;
    return scribble_from_drag(drag_, g);
  }
  CirculatingRegion whirl_now() const {
    Polyline path;
    for (const auto& d : drag_) path.push_back(d.position);
    return whirl_from_drag(drag_.front().position, path, spin_, tool_ == Tool::kRadiant, 16);
  }
  MaskStroke brush_now() const {
    MaskStroke b;
    for (const auto& d : drag_) b.path.push_back(d.position);
    b.radius = brush_radius_;
    b.erase = erase_;
    return b;
  }

  /// The rectangle corner or polygon vertex within 8 window pixels of w.
  bool grab_vertex(const Vec2& w) {
    const Project& p = s_.history().project();
    double best = 8;
    grab_ = {};
    for (std::size_t k = 0; k < p.regions.size(); ++k) {
      const Rect& r = p.regions[k];
      const Vec2 c[4] = {{1.0 * r.x, 1.0 * r.y},
                         {1.0 * (r.x + r.width), 1.0 * r.y},
                         {1.0 * (r.x + r.width), 1.0 * (r.y + r.height)},
                         {1.0 * r.x, 1.0 * (r.y + r.height)}};
      for (int q = 0; q < 4; ++q)
        if (const double d = norm(to_window(c[q]) - w); d < best)
          best = d, grab_ = {static_cast<int>(k), -1, q};
    }
    for (std::size_t k = 0; k < p.polygons.size(); ++k)
      for (std::size_t q = 0; q < p.polygons[k].size(); ++q)
        if (const double d = norm(to_window(p.polygons[k][q]) - w); d < best)
          best = d, grab_ = {-1, static_cast<int>(k), static_cast<int>(q)};
    return grab_.rect >= 0 || grab_.polygon >= 0;
  }

  /// The project with the grabbed vertex at to (painting pixels).
  void move_vertex(Project& p, const Vec2& to) const {
    const Vec2 at = clamp_to_painting(to);
    if (grab_.rect >= 0) {
      Rect& r = p.regions[grab_.rect];
      // The corner opposite the grabbed one stays.
      const int q = grab_.vertex;
      const double ox = (q == 0 || q == 3) ? r.x + r.width : r.x;
      const double oy = (q == 0 || q == 1) ? r.y + r.height : r.y;
      const int x0 = static_cast<int>(std::floor(std::min(ox, at.x)));
      const int y0 = static_cast<int>(std::floor(std::min(oy, at.y)));
      const int x1 = static_cast<int>(std::ceil(std::max(ox, at.x)));
      const int y1 = static_cast<int>(std::ceil(std::max(oy, at.y)));
      r = {x0, y0, std::max(8, x1 - x0), std::max(8, y1 - y0)};
    } else if (grab_.polygon >= 0) {
      p.polygons[grab_.polygon][grab_.vertex] = at;
    }
  }

  void finish_gesture() {
    gesture_ = false;
    if (grab_.rect >= 0 || grab_.polygon >= 0) {
      const Vec2 to = drag_.back().position;
      Project moved = s_.history().project();
      move_vertex(moved, to);
      if (grab_.polygon >= 0 && polygon_self_intersects(moved.polygons[grab_.polygon])) {
        note("the polygon would cross itself: not moved");
      } else {
        const bool rect = grab_.rect >= 0;
        edit(rect ? "flow rectangle edited" : "flow polygon edited",
             [&](Project& q) { move_vertex(q, to); });
      }
      grab_ = {};
      drag_.clear();
      return;
    }
    switch (tool_) {
      case Tool::kScribble:
        if (const auto sc = scribble_now())
          edit("scribble", [&](Project& p) { p.scribbles.push_back(*sc); });
        break;
      case Tool::kWhirl:
      case Tool::kRadiant: {
        const CirculatingRegion w = whirl_now();
        const Rect& r = shown_.field_rect;
        if (w.centre.x < r.x || w.centre.y < r.y || w.centre.x >= r.x + r.width ||
            w.centre.y >= r.y + r.height) {
          note("a whirl's centre must lie in the flow region's box: not added");
          break;
        }
        edit(w.radiant ? "radiant centre" : "whirl", [&](Project& p) { p.whirls.push_back(w); });
        break;
      }
      case Tool::kRect: {
        const Vec2 a = clamp_to_painting(drag_.front().position);
        const Vec2 b = clamp_to_painting(drag_.back().position);
        const int x0 = static_cast<int>(std::floor(std::min(a.x, b.x)));
        const int y0 = static_cast<int>(std::floor(std::min(a.y, b.y)));
        const int x1 = static_cast<int>(std::ceil(std::max(a.x, b.x)));
        const int y1 = static_cast<int>(std::ceil(std::max(a.y, b.y)));
        if (x1 - x0 < 8 || y1 - y0 < 8) {
          note("a flow rectangle needs at least 8 x 8 pixels");
          break;
        }
        edit("flow rectangle", [&](Project& p) {
          p.regions.push_back({x0, y0, x1 - x0, y1 - y0});
        });
        break;
      }
      case Tool::kObstacle:
        edit(erase_ ? "obstacle erased" : "obstacle painted",
             [&](Project& p) { p.obstacle_brush.push_back(brush_now()); });
        break;
      case Tool::kFreeze:
        edit(erase_ ? "freeze erased" : "freeze painted",
             [&](Project& p) { p.freeze_brush.push_back(brush_now()); });
        break;
      case Tool::kWater:
        edit(erase_ ? "water erased" : "water painted",
             [&](Project& p) { p.water_brush.push_back(brush_now()); });
        break;
      default:
        break;
    }
    drag_.clear();
  }

  void finish_polygon() {
    if (polygon_.size() < 3) {
      note("a polygon needs at least 3 points");
      return;
    }
    if (polygon_self_intersects(polygon_)) {
      note("the polygon crosses itself: not added");
      polygon_.clear();
      return;
    }
    const Polyline poly = polygon_;
    polygon_.clear();
    edit("flow polygon", [&](Project& p) { p.polygons.push_back(poly); });
  }

  /// Removes the nearest scribble, whirl, flow rectangle or polygon within
  /// 10 window pixels of p (inside, for regions).
  void delete_at(const Vec2& p) {
    const Project& pr = s_.history().project();
    const double reach = 10 / scale_;
    double best = reach;
    std::function<void(Project&)> what;
    std::string label;
    for (std::size_t k = 0; k < pr.scribbles.size(); ++k) {
      const Polyline& line = pr.scribbles[k].path;
      const double d = project_onto_polyline(p, line, cumulative_arc_length(line)).distance;
      if (d < best)
        best = d, label = "scribble deleted",
        what = [k](Project& q) { q.scribbles.erase(q.scribbles.begin() + static_cast<long>(k)); };
    }
    for (std::size_t k = 0; k < pr.whirls.size(); ++k) {
      const double d = std::min(norm(p - pr.whirls[k].centre),
                                std::abs(norm(p - pr.whirls[k].centre) - pr.whirls[k].radius));
      if (d < best)
        best = d, label = "whirl deleted",
        what = [k](Project& q) { q.whirls.erase(q.whirls.begin() + static_cast<long>(k)); };
    }
    if (!what) {
      for (std::size_t k = 0; k < pr.regions.size(); ++k) {
        const Rect& r = pr.regions[k];
        if (p.x >= r.x && p.y >= r.y && p.x < r.x + r.width && p.y < r.y + r.height) {
          label = "flow rectangle deleted";
          what = [k](Project& q) { q.regions.erase(q.regions.begin() + static_cast<long>(k)); };
        }
      }
      for (std::size_t k = 0; k < pr.polygons.size(); ++k)
        if (point_in_polygon(p, pr.polygons[k])) {
          label = "flow polygon deleted";
          what = [k](Project& q) { q.polygons.erase(q.polygons.begin() + static_cast<long>(k)); };
        }
    }
    if (what)
      edit(label, what);
    else
      note("nothing to delete there");
  }

  // ---- the field ------------------------------------------------------------------------------
  /// Starts a field for what is shown now when it changed: in the frame
  /// with a script, else on a worker thread (one at a time; the newest wins).
  void request(bool first) {
    const Project p = with_gesture();
    // A drag's updates are capped: its release asks again for the full field.
    const bool live =
        gesture_ && grab_.rect < 0 && grab_.polygon < 0 &&
        (tool_ == Tool::kScribble || tool_ == Tool::kWhirl || tool_ == Tool::kRadiant);
    const std::string key = p.to_json().dump() + (live ? " (dragging)" : "");
    if (!first && key == requested_) return;
    if (pending_.valid()) return;  // the next frame asks again
    requested_ = key;
    const bool warm = !first;
    const int steps = live ? o_.drag_steps : -1;
    EditSession* s = &s_;
    auto job = [s, p, warm, steps]() { return s->view(p, warm, steps); };
    if (script_ || first) {
      std::promise<EditView> done;
      try {
        done.set_value(job());
      } catch (...) {
        done.set_exception(std::current_exception());
      }
      pending_ = done.get_future();
      collect();
    } else {
      pending_ = std::async(std::launch::async, job);
    }
  }

  void collect() {
    if (!pending_.valid() ||
        pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      return;
    try {
      shown_ = pending_.get();
      ++report_.updates;
      report_.update_seconds += shown_.seconds;
      report_.max_update_seconds = std::max(report_.max_update_seconds, shown_.seconds);
      overlay_dirty_ = true;
    } catch (const std::exception& e) {
      note(std::string("the field failed: ") + e.what());
    }
  }

  void refresh_overlay() {
    if (!overlay_dirty_) return;
    overlay_dirty_ = false;
    masks_tex_.upload(mask_overlay(shown_, show_water_));
    if (overlay_ == Overlay::kLic) {
      FieldPictureOptions fo;
      const Rect& r = shown_.field_rect;
      fo.scale = std::min(1.0, 420.0 / std::max(r.width, r.height));
      fo.lic_length = 8;
      fo.arrow_spacing = 0;
      fo.painting_weight = 0.45;
      lic_tex_.upload(render_field_picture(s_.painting(), shown_.field.field, shown_.field.solid,
                                           shown_.field.singularities, shown_.field.regions, fo));
    }
  }

  void advance_particles() {
    if (overlay_ != Overlay::kParticles) return;
    const FlowGrid& f = shown_.field.field;
    if (f.size() == 0) return;
    const Rect& r = shown_.field_rect;
    std::uniform_real_distribution<double> ux(r.x, r.x + r.width), uy(r.y, r.y + r.height);
    std::uniform_int_distribution<int> life(40, 120);
    if (particles_.size() != static_cast<std::size_t>(o_.particles)) {
      particles_.clear();
      for (int k = 0; k < o_.particles; ++k)
        particles_.push_back({{ux(rng_), uy(rng_)}, life(rng_)});
    }
    for (auto& q : particles_) {
      const Vec2 v = f.sample(q.at);
      q.at += v;
      --q.age;
      const bool out =
          q.at.x < r.x || q.at.y < r.y || q.at.x >= r.x + r.width || q.at.y >= r.y + r.height;
      if (out || q.age <= 0 || norm(v) < 1e-3 || !in_region(q.at))
        q = {{ux(rng_), uy(rng_)}, life(rng_)};
    }
  }

  // ---- the animation ---------------------------------------------------------------------------
  /// While playing, prepares the animation of the current project when it
  /// changed and no gesture drags (in the frame with a script).
  void request_animation() {
    if (!playing_ || gesture_ || preparing_.valid()) return;
    const std::string key = s_.history().project().to_json().dump();
    if (key == animated_) return;
    animated_ = key;
    const Project p = s_.history().project();
    const auto make = o_.animate;
    note("preparing the animation");
    if (script_) {
      std::promise<std::shared_ptr<const AnimatedWater>> done;
      try {
        done.set_value(make(p));
      } catch (...) {
        done.set_exception(std::current_exception());
      }
      preparing_ = done.get_future();
    } else {
      preparing_ = std::async(std::launch::async, [make, p]() { return make(p); });
    }
  }

  void collect_animation() {
    if (!preparing_.valid() ||
        preparing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      return;
    try {
      water_ = preparing_.get();
      const cv::Mat& im = water_->source.painting;
      const double k = std::min(1.0, 2048.0 / std::max(im.cols, im.rows));
      const int w = std::max(1, static_cast<int>(im.cols * k)),
                h = std::max(1, static_cast<int>(im.rows * k));
      water_tex_ = std::make_unique<WaterTexture>(w, h);
      strokes_ = std::make_unique<StrokeRenderer>(
          im, water_->source.background, water_->source.obstacles, water_->source.ink_share);
      if (w != im.cols) strokes_->set_copy_size(w, h);
      water_base_ = water_->source.background.clone();
      note("playing");
    } catch (const std::exception& e) {
      water_.reset();
      note(std::string("the animation failed: ") + e.what());
    }
  }

  /// This frame's water into its texture (one animation frame per drawn
  /// frame with a script, else by the clock).
  void draw_water() {
    if (!playing_ || !water_ || !water_tex_) return;
    const double f = script_ ? frame_ - play_from_ : now() * o_.fps;
    const WaterSource& src = water_->source;
    if (src.texture) {
      src.texture(f, water_base_);
      strokes_->update_background(water_base_, src.texture_box);
    }
    water_tex_->bind();
    strokes_->draw(src.meshes(f), {0, 0, src.painting.cols, src.painting.rows});
    win_.bind_framebuffer();
  }

  bool in_region(const Vec2& p) const {
    const cv::Mat& m = shown_.region;
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    return !m.empty() && x >= 0 && y >= 0 && x < m.cols && y < m.rows && m.at<uchar>(y, x) != 0;
  }

  // ---- drawing --------------------------------------------------------------------------------
  void draw_canvas() {
    refresh_overlay();
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const cv::Mat& im = s_.painting();
    const Vec2 a = to_window({0, 0}),
               b = to_window({static_cast<double>(im.cols), static_cast<double>(im.rows)});
    if (playing_ && water_tex_)  // the FBO's rows run bottom-up
      dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(water_tex_->texture())),
                   iv(a), iv(b), ImVec2(0, 1), ImVec2(1, 0));
    else
      dl->AddImage(painting_tex_.id(), iv(a), iv(b));
    if (o_.bare) return;
    dl->AddImage(masks_tex_.id(), iv(a), iv(b));
    const Rect& r = shown_.field_rect;
    const Vec2 ra = to_window({static_cast<double>(r.x), static_cast<double>(r.y)});
    const Vec2 rb =
        to_window({static_cast<double>(r.x + r.width), static_cast<double>(r.y + r.height)});
    if (overlay_ == Overlay::kLic && !lic_tex_.empty())
      dl->AddImage(lic_tex_.id(), iv(ra), iv(rb), ImVec2(0, 0), ImVec2(1, 1),
                   IM_COL32(255, 255, 255, 210));
    if (overlay_ == Overlay::kArrows) draw_arrows(dl);
    if (overlay_ == Overlay::kParticles)
      for (const auto& q : particles_) {
        const Vec2 w = to_window(q.at);
        dl->AddRectFilled(iv(w - Vec2{1, 1}), iv(w + Vec2{1, 1}), IM_COL32(255, 255, 255, 220));
      }
    const Project& p = s_.history().project();
    const ImU32 region_col = IM_COL32(255, 220, 60, 255);
    for (const Rect& q : p.regions)
      dl->AddRect(
          iv(to_window({static_cast<double>(q.x), static_cast<double>(q.y)})),
          iv(to_window({static_cast<double>(q.x + q.width), static_cast<double>(q.y + q.height)})),
          region_col, 0, 0, 2);
    for (const Polyline& q : p.polygons) draw_line(dl, q, region_col, true);
    for (const Scribble& sc : p.scribbles) draw_scribble(dl, sc, IM_COL32(255, 70, 200, 255));
    for (const CirculatingRegion& w : p.whirls) draw_whirl(dl, w, IM_COL32(255, 230, 0, 255));
    // The gesture in progress.
    const ImU32 live = IM_COL32(120, 255, 120, 255);
    if (gesture_ && !drag_.empty() && (grab_.rect >= 0 || grab_.polygon >= 0)) {
      Project moved = p;
      move_vertex(moved, drag_.back().position);
      if (grab_.rect >= 0) {
        const Rect& q = moved.regions[grab_.rect];
        dl->AddRect(iv(to_window({1.0 * q.x, 1.0 * q.y})),
                    iv(to_window({1.0 * (q.x + q.width), 1.0 * (q.y + q.height)})), live, 0, 0, 2);
      } else {
        draw_line(dl, moved.polygons[grab_.polygon], live, true);
      }
    } else if (gesture_ && !drag_.empty()) {
      if (tool_ == Tool::kScribble) {
        if (const auto sc = scribble_now()) draw_scribble(dl, *sc, live);
      } else if (tool_ == Tool::kWhirl || tool_ == Tool::kRadiant) {
        draw_whirl(dl, whirl_now(), live);
      } else if (tool_ == Tool::kRect) {
        dl->AddRect(iv(to_window(drag_.front().position)), iv(to_window(drag_.back().position)),
                    live, 0, 0, 2);
      } else {
        const MaskStroke bs = brush_now();
        for (const Vec2& q : bs.path)
          dl->AddCircleFilled(iv(to_window(q)), static_cast<float>(bs.radius * scale_),
                              bs.erase ? IM_COL32(0, 0, 0, 60) : IM_COL32(120, 255, 120, 60));
      }
    }
    if (!polygon_.empty()) draw_line(dl, polygon_, live, false);
    for (const Vec2& q : polygon_) dl->AddCircleFilled(iv(to_window(q)), 4, live);
  }

  void draw_line(ImDrawList* dl, const Polyline& line, ImU32 col, bool closed) const {
    std::vector<ImVec2> pts;
    for (const Vec2& q : line) pts.push_back(iv(to_window(q)));
    if (pts.size() >= 2)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col,
                      closed ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
  }

  void draw_arrow(ImDrawList* dl, const Vec2& from, const Vec2& to, ImU32 col, float w) const {
    dl->AddLine(iv(from), iv(to), col, w);
    const Vec2 d = to - from;
    const double l = norm(d);
    if (l < 3) return;
    const Vec2 u = d / l, n{-u.y, u.x};
    const double h = std::min(8.0, 0.4 * l);
    dl->AddTriangleFilled(iv(to), iv(to - u * h + n * (0.5 * h)), iv(to - u * h - n * (0.5 * h)),
                          col);
  }

  void draw_scribble(ImDrawList* dl, const Scribble& sc, ImU32 col) const {
    draw_line(dl, sc.path, col, false);
    if (sc.path.size() >= 2)
      draw_arrow(dl, to_window(sc.path[sc.path.size() - 2]), to_window(sc.path.back()), col, 3);
  }

  void draw_whirl(ImDrawList* dl, const CirculatingRegion& w, ImU32 col) const {
    const Vec2 c = to_window(w.centre);
    const float rad = static_cast<float>(w.radius * scale_);
    dl->AddCircle(iv(c), rad, col, 48, 2.0f);
    dl->AddCircleFilled(iv(c), 3, col);
    if (w.radiant) {
      for (int k = 0; k < 4; ++k) {
        const double a = k * std::acos(-1.0) / 2;
        const Vec2 u{std::cos(a), std::sin(a)};
        draw_arrow(dl, c + u * (0.3 * rad), c + u * (0.9 * rad), col, 2);
      }
      return;
    }
    // Two arrowheads on the ring, in the spin's sense (y down: +1 clockwise).
    for (int k = 0; k < 2; ++k) {
      const double a = k * std::acos(-1.0);
      const Vec2 q = c + Vec2{std::cos(a), std::sin(a)} * rad;
      const Vec2 t = Vec2{-std::sin(a), std::cos(a)} * static_cast<double>(w.spin);
      draw_arrow(dl, q - t * 10.0, q + t * 10.0, col, 2);
    }
  }

  void draw_arrows(ImDrawList* dl) const {
    const FlowGrid& f = shown_.field.field;
    if (f.size() == 0) return;
    const Rect& r = shown_.field_rect;
    const double step = 28 / scale_;  // 28 window pixels apart
    // Arrows scaled by the 90th percentile of the moving cells' speeds (a
    // whirl's fast ring would shrink the rest to dots), capped at twice it.
    std::vector<float> speeds;
    for (std::size_t c = 0; c < f.size(); ++c) {
      const float m = std::hypot(f.u[c], f.v[c]);
      if (m > 1e-4f) speeds.push_back(m);
    }
    if (speeds.empty()) return;
    const auto at = speeds.begin() + static_cast<long>(0.9 * (speeds.size() - 1));
    std::nth_element(speeds.begin(), at, speeds.end());
    const double top = *at;
    if (top <= 0) return;
    for (double y = r.y + step / 2; y < r.y + r.height; y += step)
      for (double x = r.x + step / 2; x < r.x + r.width; x += step) {
        if (!in_region({x, y})) continue;
        Vec2 v = f.sample({x, y}) / top;
        if (norm(v) > 2) v = v * (2 / norm(v));
        const Vec2 from = to_window({x, y});
        draw_arrow(dl, from, from + v * 20.0, IM_COL32(20, 20, 20, 230), 1.5f);
      }
  }

  void panels() {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(250, 0), ImGuiCond_Always);
    ImGui::Begin("Tools", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    for (const auto& [t, n] : kTools)
      if (ImGui::RadioButton(n, tool_ == t)) panel("tool", n);
    if (tool_ == Tool::kWhirl) {
      ImGui::Separator();
      if (ImGui::RadioButton("clockwise", spin_ > 0)) panel("spin", "clockwise");
      ImGui::SameLine();
      if (ImGui::RadioButton("counter", spin_ < 0)) panel("spin", "counterclockwise");
    }
    float br = static_cast<float>(brush_radius_), sr = static_cast<float>(scribble_radius_);
    if (ImGui::SliderFloat("brush px", &br, 1, 100)) panel("brush_radius", br);
    if (ImGui::SliderFloat("scribble px", &sr, 2, 100)) panel("scribble_radius", sr);
    bool er = erase_;
    if (ImGui::Checkbox("erase (brushes)", &er)) panel("erase", er);
    ImGui::End();

    const Project& p = s_.history().project();
    const cv::Size ws = win_.window_size();
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(ws.width) - 268, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(260, 0), ImGuiCond_Always);
    ImGui::Begin("Field", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    bool ns = p.field.navier_stokes, ts = p.field.tensor_smoothing,
         ls = p.field.laplacian_smoothing, aw = p.field.whirls, sw = show_water_;
    if (ImGui::Checkbox("Navier-Stokes", &ns)) panel("navier_stokes", ns);
    if (ImGui::Checkbox("tensor smoothing", &ts)) panel("tensor", ts);
    if (ImGui::Checkbox("Laplacian smoothing", &ls)) panel("laplacian", ls);
    if (ImGui::Checkbox("whirls from arcs", &aw)) panel("auto_whirls", aw);
    if (!speed_drag_) speed_ui_ = static_cast<float>(p.field.speed);
    ImGui::SliderFloat("speed", &speed_ui_, 0, 4);
    speed_drag_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) panel("speed", speed_ui_);
    if (ImGui::Checkbox("show water", &sw)) panel("show_water", sw);
    if (o_.animate) {
      bool pl = playing_;
      ImGui::SameLine();
      if (ImGui::Checkbox("play", &pl)) panel("play", pl);
    }
    for (const auto& [ov, n] : kOverlays) {
      if (ImGui::RadioButton(n, overlay_ == ov)) panel("overlay", n);
      if (ov != Overlay::kNone) ImGui::SameLine();
    }
    ImGui::Separator();
    ImGui::Text("%zu scribbles, %zu whirls, %d moving strokes", p.scribbles.size(), p.whirls.size(),
                shown_.water_strokes);
    ImGui::Text("field %.0f ms, %d NS steps", 1000 * shown_.seconds, shown_.field.fluid_steps);
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(8, static_cast<float>(ws.height) - 74), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ws.width) - 16, 0), ImGuiCond_Always);
    ImGui::Begin("History", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar);
    const ProjectHistory& h = s_.history();
    ImGui::BeginDisabled(!h.can_undo());
    if (ImGui::Button("Undo")) panel("undo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!h.can_redo());
    if (ImGui::Button("Redo")) panel("redo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button(h.modified() ? "Save *" : "Save")) panel("save", {});
    ImGui::SameLine();
    if (ImGui::Button("Fit")) panel("fit", {});
    ImGui::SameLine();
    if (ImGui::Button("Region")) panel("fit_region", {});
    ImGui::SameLine();
    ImGui::Text("%s  |  undo: %s  redo: %s", status_.c_str(), h.undo_label().c_str(),
                h.redo_label().c_str());
    ImGui::End();
  }

  struct Particle {
    Vec2 at;
    int age = 0;
  };

  EditSession& s_;
  const FlowEditorOptions& o_;
  WindowBackend& win_;
  const bool script_ = !o_.script.empty() || o_.headless;
  std::mt19937_64 rng_;
  std::chrono::steady_clock::time_point start_;
  int frame_ = 0;
  bool quit_ = false;
  // Input.
  EditorPointer ptr_;
  Vec2 last_mouse_;
  InputEdges edges_;
  // View.
  double scale_ = 1;
  Vec2 offset_;
  // Tools.
  Tool tool_ = Tool::kScribble;
  Overlay overlay_ = Overlay::kLic;
  int spin_ = 1;
  double brush_radius_ = 12, scribble_radius_ = 12;
  bool erase_ = false, show_water_ = true;
  float speed_ui_ = 1;
  bool speed_drag_ = false;
  bool gesture_ = false;
  /// The region vertex a drag holds: a rectangle's corner (0..3 from the
  /// top left, clockwise) or a polygon's vertex.
  struct Grab {
    int rect = -1, polygon = -1, vertex = -1;
  } grab_;
  std::vector<DragSample> drag_;
  Polyline polygon_;
  std::string status_ = "ready";
  // The field.
  std::string requested_;
  std::future<EditView> pending_;
  EditView shown_;
  bool overlay_dirty_ = true;
  ImageTexture painting_tex_, masks_tex_, lic_tex_;
  // The animation.
  bool playing_ = false;
  int play_from_ = 0;
  std::string animated_;
  std::future<std::shared_ptr<const AnimatedWater>> preparing_;
  std::shared_ptr<const AnimatedWater> water_;
  std::unique_ptr<WaterTexture> water_tex_;
  std::unique_ptr<StrokeRenderer> strokes_;
  cv::Mat water_base_;
  std::vector<Particle> particles_;
  FlowEditorReport report_;
};

std::string json_string(const nlohmann::json& e, const std::string& key, const std::string& src) {
  if (!e[key].is_string()) throw InputError(src + ": " + key, "expected a string");
  return e[key].get<std::string>();
}
bool json_bool(const nlohmann::json& e, const std::string& key, const std::string& src) {
  if (!e[key].is_boolean()) throw InputError(src + ": " + key, "expected true or false");
  return e[key].get<bool>();
}

EditorEvent event_from_json(const nlohmann::json& e, const std::string& src) {
  if (!e.is_object()) throw InputError(src, "an event is an object");
  EditorEvent ev;
  if (!e.contains("frame") || !e["frame"].is_number_integer() || e["frame"].get<long long>() < 0 ||
      e["frame"].get<long long>() > 10'000'000)
    throw InputError(src + ": frame", "expected an integer frame in [0, 10000000]");
  ev.frame = e["frame"].get<int>();
  auto position = [&](EditorEvent& x) {
    const bool at = e.contains("at"), window = e.contains("window");
    if (at == window)
      throw InputError(src, "give the mouse \"at\" [x, y] (painting) or \"window\"");
    const Polyline p = json_points(nlohmann::json::array({e[at ? "at" : "window"]}),
                                   src + (at ? ": at" : ": window"));
    x.position = p[0];
    x.in_painting = at;
  };
  const int kinds = e.contains("mouse") + e.contains("key") + e.contains("panel") +
                    e.contains("screenshot") + e.contains("wheel");
  if (kinds != 1)
    throw InputError(src,
                     "an event is one of \"mouse\", \"wheel\", \"key\", \"panel\", \"screenshot\"");
  if (e.contains("mouse")) {
    const std::string m = json_string(e, "mouse", src);
    if (m == "down")
      ev.kind = Kind::kMouseDown;
    else if (m == "move")
      ev.kind = Kind::kMouseMove;
    else if (m == "up")
      ev.kind = Kind::kMouseUp;
    else
      throw InputError(src + ": mouse",
                       "expected \"down\", \"move\" or \"up\", found \"" + m + "\"");
    position(ev);
    if (e.contains("ctrl")) ev.ctrl = json_bool(e, "ctrl", src);
    if (e.contains("shift")) ev.shift = json_bool(e, "shift", src);
    if (e.contains("button")) {
      const std::string b = json_string(e, "button", src);
      if (b != "left" && b != "right")
        throw InputError(src + ": button", "expected \"left\" or \"right\"");
      ev.button = b == "right";
    }
  } else if (e.contains("wheel")) {
    ev.kind = Kind::kWheel;
    ev.wheel = json_number(e, "wheel", src);
    if (!(std::abs(ev.wheel) <= 100)) throw InputError(src + ": wheel", "must lie in [-100, 100]");
    position(ev);
    ev.kind = Kind::kWheel;
  } else if (e.contains("key")) {
    ev.kind = Kind::kKey;
    ev.key = json_string(e, "key", src);
    if (e.contains("ctrl")) ev.ctrl = json_bool(e, "ctrl", src);
    if (e.contains("shift")) ev.shift = json_bool(e, "shift", src);
  } else if (e.contains("panel")) {
    ev.kind = Kind::kPanel;
    ev.panel = json_string(e, "panel", src);
    if (e.contains("value")) ev.value = e["value"];
  } else {
    ev.kind = Kind::kScreenshot;
    ev.path = json_string(e, "screenshot", src);
    if (ev.path.empty()) throw InputError(src + ": screenshot", "names no file");
  }
  return ev;
}

}  // namespace

std::vector<EditorEvent> read_editor_script(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("events") || !doc["events"].is_array())
    throw InputError(path, "expected {\"events\": [...]}");
  const auto& list = doc["events"];
  if (list.size() > 1'000'000) throw InputError(path, "more than 1000000 events");
  std::vector<EditorEvent> out;
  for (std::size_t k = 0; k < list.size(); ++k)
    out.push_back(event_from_json(list[k], path + ": events[" + std::to_string(k) + "]"));
  // A wheel event turns at a place: it moves the pointer there first.
  std::vector<EditorEvent> with_moves;
  for (const EditorEvent& e : out) {
    if (e.kind == Kind::kWheel) {
      EditorEvent m = e;
      m.kind = Kind::kMouseMove;
      with_moves.push_back(m);
    }
    with_moves.push_back(e);
  }
  return with_moves;
}

FlowEditorReport run_flow_editor(EditSession& session, const FlowEditorOptions& o) {
  return run_in_editor_window(o, [&](WindowBackend& win) {
    FlowEditor editor(session, o, win);
    return editor.run();
  });
}

}  // namespace inkflow
