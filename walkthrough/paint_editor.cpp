#include "walkthrough/paint_editor.h"

#include "walkthrough/editor_frame.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <set>

#include "core/error.h"
#include "core/image_io.h"
#include "walkthrough/camera_controller.h"

namespace inkflow {

namespace {

using Kind = EditorEvent::Kind;

const std::vector<std::string> kFieldKinds = {"fluid",  "vortex",   "rbf",
                                              "hybrid", "gradient", "constant"};

/// The region a click chose: a listed seed or mask region (selector), or a
/// mean-shift region (its merge set of ids).
struct Selection {
  int overlay = -1;      ///< the selector of a seed or mask region, or -1
  std::vector<int> ids;  ///< the mean-shift ids (sorted) when overlay < 0
  bool empty() const { return overlay < 0 && ids.empty(); }
};

class PaintEditor {
 public:
  PaintEditor(const PaintEditInputs& in, const FlowEditorOptions& o, WindowBackend& win)
      : in_(in), o_(o), win_(win), config_(in.config), start_(std::chrono::steady_clock::now()) {
    INKFLOW_CHECK(!in.image.empty() && in.segments.size() == in.image.size());
    image_tex_.upload(in.image);
    fit();
    request();
    if (script_) wait();
    collect();
  }
  ~PaintEditor() {
    if (pending_.valid()) pending_.wait();
  }

  PaintEditReport run() {
    while (!win_.should_close()) frame();
    if (pending_.valid()) pending_.wait();
    collect();
    report_.run.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    report_.config = config_;
    report_.painting = shown_.painting;
    return report_;
  }

 private:
  void frame() {
    const auto t0 = std::chrono::steady_clock::now();
    win_.poll();
    const std::vector<const EditorEvent*> events = events_at(o_.script, frame_);
    ptr_.begin_frame(win_, script_, events, [this](const Vec2& p) { return to_window(p); });
    const ImGuiIO& io = ImGui::GetIO();
    const bool canvas = !io.WantCaptureMouse || dragging_ >= 0;
    for (const EditorEvent* e : events)
      if (e->kind == Kind::kPanel) panel(e->panel, e->value);
    panels();
    canvas_input(canvas);
    for (const EditorEvent* e : events)
      if (e->kind == Kind::kKey) key(e->key, e->ctrl, e->shift);
    if (!script_ && !io.WantCaptureKeyboard) window_keys();
    if (config_key() != rendered_key_ && dragging_ < 0) request();
    if (script_) wait();
    collect();
    draw_canvas();
    present_editor_frame(win_, events, [this](const std::string& n) { note(n); });
    ++report_.run.frames;
    ++frame_;
    if (o_.max_frames > 0 && frame_ >= o_.max_frames) quit_ = true;
    if (quit_) {
      if (!o_.screenshot.empty())
        write_editor_screenshot(win_, o_.screenshot, [this](const std::string& n) { note(n); });
      win_.close();
    }
    win_.swap();
    report_.run.frame_seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ptr_.end_frame();
  }

  void fit() {
    const cv::Size w = win_.window_size();
    const double left = 300, m = 16;
    scale_ = std::max(1e-3, std::min((w.width - left - 2 * m) / in_.image.cols,
                                     (w.height - 90 - 2 * m) / in_.image.rows));
    offset_ = {left + (w.width - left - scale_ * in_.image.cols) / 2,
               m + (w.height - 90 - 2 * m - scale_ * in_.image.rows) / 2};
  }
  Vec2 to_window(const Vec2& p) const { return offset_ + p * scale_; }
  Vec2 to_image(const Vec2& w) const { return (w - offset_) / scale_; }

  void note(const std::string& n) {
    status_ = n;
    report_.run.notes.push_back(n);
  }

  std::string config_key() const { return config_.to_json().dump(); }

  /// Makes next the config (an undoable step) when it differs.
  void change(const std::string& label, const PaintConfig& next) {
    if (next.to_json() == config_.to_json()) return;
    undo_.push_back({label, config_});
    redo_.clear();
    config_ = next;
    note(label);
  }

  // ---- regions ------------------------------------------------------------------------------
  /// The merge set holding id (or {id}).
  std::vector<int> merge_set(const PaintConfig& c, int id) const {
    for (const auto& m : c.merge)
      if (std::find(m.begin(), m.end(), id) != m.end()) {
        std::vector<int> s = m;
        std::sort(s.begin(), s.end());
        return s;
      }
    return {id};
  }

  /// The region under image point p.
  Selection pick(const Vec2& p) const {
    Selection s;
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    if (x < 0 || y < 0 || x >= in_.image.cols || y >= in_.image.rows) return s;
    const cv::Mat& labels = shown_.labels;
    if (!labels.empty()) {
      const int r = labels.at<int>(y, x) - shown_.base_count;
      if (r >= 0 && r < static_cast<int>(shown_.overlays.size())) {
        s.overlay = shown_.overlays[r];
        return s;
      }
    }
    s.ids = merge_set(config_, in_.segments.at<int>(y, x));
    return s;
  }

  /// The selector of sel in c (made, with the defaults, when none lists it).
  int selector_of(PaintConfig& c, const Selection& sel, bool make) const {
    if (sel.overlay >= 0)
      return sel.overlay < static_cast<int>(c.selectors.size()) ? sel.overlay : -1;
    for (std::size_t k = 0; k < c.selectors.size(); ++k)
      for (int id : c.selectors[k].ids)
        if (std::binary_search(sel.ids.begin(), sel.ids.end(), id)) return static_cast<int>(k);
    if (!make || sel.ids.empty()) return -1;
    RegionSelector rs;
    rs.ids = {sel.ids.front()};
    rs.where = "region " + std::to_string(sel.ids.front());
    c.selectors.push_back(rs);
    c.settings.push_back(c.defaults);
    c.settings.back().vortex.particles.clear();
    return static_cast<int>(c.selectors.size()) - 1;
  }

  /// Merges the mean-shift region under p into the selection.
  void merge_into_selection(const Vec2& p) {
    const Selection t = pick(p);
    if (selected_.overlay >= 0 || t.overlay >= 0 || selected_.ids.empty() || t.ids.empty()) {
      note("only mean-shift regions merge (not seeded or mask regions)");
      return;
    }
    if (std::binary_search(selected_.ids.begin(), selected_.ids.end(), t.ids.front())) return;
    PaintConfig next = config_;
    std::vector<int> joined = selected_.ids;
    joined.insert(joined.end(), t.ids.begin(), t.ids.end());
    std::sort(joined.begin(), joined.end());
    auto& m = next.merge;
    m.erase(std::remove_if(m.begin(), m.end(),
                           [&](const std::vector<int>& set) {
                             for (int id : set)
                               if (std::binary_search(joined.begin(), joined.end(), id))
                                 return true;
                             return false;
                           }),
            m.end());
    m.push_back(joined);
    // The merged region keeps the selection's settings: the clicked one's listing goes.
    const int keep = selector_of(next, selected_, false);
    for (int k = static_cast<int>(next.selectors.size()) - 1; k >= 0; --k) {
      if (k == keep || next.selectors[k].ids.empty()) continue;
      bool theirs = false;
      for (int id : next.selectors[k].ids)
        theirs |= std::binary_search(t.ids.begin(), t.ids.end(), id);
      if (theirs) {
        next.selectors.erase(next.selectors.begin() + k);
        next.settings.erase(next.settings.begin() + k);
      }
    }
    selected_.ids = joined;
    change("merged " + std::to_string(t.ids.front()) + " into " +
               std::to_string(selected_.ids.front()),
           next);
  }

  /// Applies f to the selected region's settings (listing it if needed).
  void set_region(const std::string& label, const std::function<void(RegionPaint&)>& f) {
    if (selected_.empty()) {
      note("select a region first");
      return;
    }
    PaintConfig next = config_;
    const int k = selector_of(next, selected_, true);
    if (k < 0) return;
    f(next.settings[k]);
    change(label, next);
  }

  // ---- particles ------------------------------------------------------------------------------
  struct ParticleRef {
    int selector = -1, index = -1;
  };
  ParticleRef particle_near(const Vec2& window) const {
    ParticleRef best;
    double d = 12;
    for (std::size_t k = 0; k < config_.settings.size(); ++k) {
      const auto& ps = config_.settings[k].vortex.particles;
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double e = norm(to_window(ps[i].position) - window);
        if (e < d) d = e, best = {static_cast<int>(k), static_cast<int>(i)};
      }
    }
    return best;
  }

  void panel(const std::string& name, const nlohmann::json& v) {
    auto need = [&](bool ok) {
      if (!ok) note("panel " + name + ": bad value " + v.dump());
      return ok;
    };
    auto number = [&](double lo, double hi) {
      return need(v.is_number() && v.get<double>() >= lo && v.get<double>() <= hi);
    };
    if (name == "tool") {
      if (need(v == "select" || v == "particle")) particle_tool_ = v == "particle";
    } else if (name == "field") {
      if (!need(v.is_string() && std::find(kFieldKinds.begin(), kFieldKinds.end(),
                                           v.get<std::string>()) != kFieldKinds.end()))
        return;
      const std::string kind = v.get<std::string>();
      set_region("field " + kind, [&](RegionPaint& r) { r.field = kind; });
    } else if (name == "angle") {
      if (number(-360, 360))
        set_region("angle", [&](RegionPaint& r) { r.angle_deg = v.get<double>(); });
    } else if (name == "spacing" || name == "width_min" || name == "width_max" ||
               name == "length_min" || name == "length_max") {
      if (!number(name == "spacing" ? 1 : 0.5, 500)) return;
      const double x = v.get<double>();
      set_region(name, [&](RegionPaint& r) {
        StrokeStyle& s = r.strokes;
        if (name == "spacing") s.spacing = x;
        if (name == "width_min") s.width_min = x, s.width_max = std::max(s.width_max, x);
        if (name == "width_max") s.width_max = x, s.width_min = std::min(s.width_min, x);
        if (name == "length_min") s.length_min = x, s.length_max = std::max(s.length_max, x);
        if (name == "length_max") s.length_max = x, s.length_min = std::min(s.length_min, x);
      });
    } else if (name == "curved") {
      if (need(v.is_boolean()))
        set_region("curved", [&](RegionPaint& r) { r.strokes.curved = v.get<bool>(); });
    } else if (name == "strength") {
      if (number(-1e6, 1e6)) strength_ = v.get<double>();
    } else if (name == "undo") {
      if (undo_.empty()) return;
      redo_.push_back({undo_.back().first, config_});
      config_ = undo_.back().second;
      undo_.pop_back();
      note("undone");
    } else if (name == "redo") {
      if (redo_.empty()) return;
      undo_.push_back({redo_.back().first, config_});
      config_ = redo_.back().second;
      redo_.pop_back();
      note("redone");
    } else if (name == "save") {
      try {
        in_.save(config_);
        ++report_.run.saves;
        note("saved");
      } catch (const std::exception& e) {
        note(std::string("save failed: ") + e.what());
      }
    } else if (name == "quit") {
      quit_ = true;
    } else {
      note("no panel " + name);
    }
  }

  void key(const std::string& k, bool ctrl, bool shift) {
    if (ctrl && k == "z" && !shift) panel("undo", {});
    if (ctrl && ((k == "z" && shift) || k == "y")) panel("redo", {});
    if (ctrl && k == "s") panel("save", {});
    if ((k == "delete" || k == "backspace") && chosen_.selector >= 0) {
      PaintConfig next = config_;
      auto& ps = next.settings[chosen_.selector].vortex.particles;
      if (chosen_.index < static_cast<int>(ps.size())) ps.erase(ps.begin() + chosen_.index);
      chosen_ = {};
      change("particle deleted", next);
    }
    if (k == "escape" && !o_.headless) quit_ = true;
  }

  void window_keys() {
    const ImGuiIO& io = ImGui::GetIO();
    const std::pair<int, const char*> keys[] = {{GLFW_KEY_Z, "z"},
                                                {GLFW_KEY_Y, "y"},
                                                {GLFW_KEY_S, "s"},
                                                {GLFW_KEY_DELETE, "delete"},
                                                {GLFW_KEY_ESCAPE, "escape"}};
    for (const auto& [code, name] : keys)
      if (edges_.pressed(code, win_.key_down(code))) key(name, io.KeyCtrl, io.KeyShift);
  }

  /// Select: a click selects, Shift+click merges. Particle: a click on a
  /// particle picks it (a drag moves it; the wheel re-weights it), elsewhere
  /// in the selected region it adds one.
  void canvas_input(bool canvas) {
    const bool pressed = ptr_.left && !ptr_.prev_left, released = !ptr_.left && ptr_.prev_left;
    const Vec2 q = to_image(ptr_.mouse);
    const Vec2 p{std::round(q.x * 100) / 100, std::round(q.y * 100) / 100};
    if (pressed && canvas) {
      const ParticleRef near = particle_near(ptr_.mouse);
      if (near.selector >= 0) {
        chosen_ = near;
        dragging_ = near.selector;
        drag_from_ = config_;
      } else if (!particle_tool_) {
        if (ptr_.shift && !selected_.empty())
          merge_into_selection(p);
        else
          selected_ = pick(p), note(selection_text());
      } else {
        const Selection at = pick(p);
        if (at.empty()) return;
        selected_ = at;
        PaintConfig next = config_;
        const int k = selector_of(next, selected_, true);
        if (k < 0) return;
        RegionPaint& r = next.settings[k];
        if (r.field != "vortex") r.field = "vortex";
        r.vortex.particles.push_back({p, strength_});
        chosen_ = {k, static_cast<int>(r.vortex.particles.size()) - 1};
        change("particle added", next);
      }
    }
    if (dragging_ >= 0 && (ptr_.left || released)) {
      auto& ps = config_.settings[chosen_.selector].vortex.particles;
      if (chosen_.index < static_cast<int>(ps.size())) ps[chosen_.index].position = p;
    }
    if (dragging_ >= 0 && released) {
      PaintConfig moved = config_;
      config_ = drag_from_;
      change("particle moved", moved);
      dragging_ = -1;
    }
    if (ptr_.wheel != 0 && canvas && chosen_.selector >= 0) {
      PaintConfig next = config_;
      auto& ps = next.settings[chosen_.selector].vortex.particles;
      if (chosen_.index < static_cast<int>(ps.size())) {
        ps[chosen_.index].strength *= std::pow(1.1, ptr_.wheel);
        change("particle re-weighted", next);
      }
    }
  }

  std::string selection_text() const {
    if (selected_.overlay >= 0) {
      std::string s = "listed region ";  // appended, not operator+ (GCC 12's -Wrestrict)
      s += std::to_string(selected_.overlay);
      return s;
    }
    if (selected_.ids.empty()) return "nothing selected";
    std::string s = "mean-shift region";
    for (int id : selected_.ids) {
      s += ' ';
      s += std::to_string(id);
    }
    return s;
  }

  // ---- rendering ------------------------------------------------------------------------------
  void request() {
    if (pending_.valid()) return;
    rendered_key_ = config_key();
    const PaintConfig c = config_;
    const auto render = in_.render;
    // Always on a worker: the paint pipeline makes its own GL context.
    pending_ = std::async(std::launch::async, [render, c]() { return render(c); });
  }
  void wait() {
    if (pending_.valid()) pending_.wait();
  }
  void collect() {
    if (!pending_.valid() ||
        pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
      return;
    try {
      shown_ = pending_.get();
      ++report_.renders;
      painting_tex_.upload(shown_.painting);
      outlines_tex_.upload(outlines());
      problem_.clear();
    } catch (const std::exception& e) {
      problem_ = e.what();
      note(std::string("the painting failed: ") + e.what());
    }
  }

  /// The regions' borders (BGRA, image-sized).
  cv::Mat outlines() const {
    const cv::Mat& l = shown_.labels;
    cv::Mat o(l.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
    for (int y = 0; y + 1 < l.rows; ++y)
      for (int x = 0; x + 1 < l.cols; ++x) {
        const int a = l.at<int>(y, x);
        if (a != l.at<int>(y, x + 1) || a != l.at<int>(y + 1, x))
          o.at<cv::Vec4b>(y, x) = cv::Vec4b(255, 255, 255, 160);
      }
    return o;
  }

  void draw_canvas() {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const Vec2 a = to_window({0, 0}), b = to_window({static_cast<double>(in_.image.cols),
                                                     static_cast<double>(in_.image.rows)});
    dl->AddImage(painting_tex_.empty() ? image_tex_.id() : painting_tex_.id(), iv(a), iv(b));
    if (show_outlines_ && !outlines_tex_.empty()) dl->AddImage(outlines_tex_.id(), iv(a), iv(b));
    for (std::size_t k = 0; k < config_.settings.size(); ++k)
      for (std::size_t i = 0; i < config_.settings[k].vortex.particles.size(); ++i) {
        const VortexParticle& q = config_.settings[k].vortex.particles[i];
        const bool sel =
            chosen_.selector == static_cast<int>(k) && chosen_.index == static_cast<int>(i);
        const Vec2 c = to_window(q.position);
        const float r =
            static_cast<float>(std::clamp(std::sqrt(std::abs(q.strength)) / 2, 4.0, 30.0));
        const ImU32 col =
            q.strength > 0 ? IM_COL32(255, 120, 40, 255) : IM_COL32(60, 170, 255, 255);
        dl->AddCircle(iv(c), r, col, 24, sel ? 3.0f : 1.5f);
        dl->AddCircleFilled(iv(c), 3, col);
      }
  }

  void panels() {
    const cv::Size ws = win_.window_size();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(284, 0), ImGuiCond_Always);
    ImGui::Begin("Region", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    if (ImGui::RadioButton("select / merge", !particle_tool_)) panel("tool", "select");
    ImGui::SameLine();
    if (ImGui::RadioButton("particle", particle_tool_)) panel("tool", "particle");
    ImGui::Checkbox("outlines", &show_outlines_);
    ImGui::TextWrapped("%s", selection_text().c_str());
    PaintConfig probe = config_;
    const int k = selected_.empty() ? -1 : selector_of(probe, selected_, true);
    if (k >= 0) {
      const RegionPaint& r = probe.settings[k];
      int kind = static_cast<int>(std::find(kFieldKinds.begin(), kFieldKinds.end(), r.field) -
                                  kFieldKinds.begin());
      std::vector<const char*> names;
      for (const auto& n : kFieldKinds) names.push_back(n.c_str());
      if (ImGui::Combo("field", &kind, names.data(), static_cast<int>(names.size())))
        panel("field", kFieldKinds[kind]);
      if (r.field == "constant") {
        float an = static_cast<float>(r.angle_deg);
        ImGui::SliderFloat("angle", &an, -180, 180);
        if (ImGui::IsItemDeactivatedAfterEdit()) panel("angle", an);
      }
      const std::pair<const char*, double> sliders[] = {{"spacing", r.strokes.spacing},
                                                        {"width_min", r.strokes.width_min},
                                                        {"width_max", r.strokes.width_max},
                                                        {"length_min", r.strokes.length_min},
                                                        {"length_max", r.strokes.length_max}};
      for (const auto& [n, x] : sliders) {
        float f = static_cast<float>(x);
        ImGui::SliderFloat(n, &f, 1, 100);
        if (ImGui::IsItemDeactivatedAfterEdit()) panel(n, f);
      }
      bool curved = r.strokes.curved;
      if (ImGui::Checkbox("curved", &curved)) panel("curved", curved);
      ImGui::Text("%zu vortex particles", r.vortex.particles.size());
    }
    float st = static_cast<float>(strength_);
    if (ImGui::SliderFloat("particle strength", &st, -2000, 2000)) panel("strength", st);
    if (!problem_.empty()) ImGui::TextWrapped("%s", problem_.c_str());
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(8, static_cast<float>(ws.height) - 74), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ws.width) - 16, 0), ImGuiCond_Always);
    ImGui::Begin("Paint history", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar);
    ImGui::BeginDisabled(undo_.empty());
    if (ImGui::Button("Undo")) panel("undo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(redo_.empty());
    if (ImGui::Button("Redo")) panel("redo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Save")) panel("save", {});
    ImGui::SameLine();
    ImGui::Text("%s%s", pending_.valid() ? "painting...  " : "", status_.c_str());
    ImGui::End();
  }

  const PaintEditInputs& in_;
  const FlowEditorOptions& o_;
  WindowBackend& win_;
  PaintConfig config_, drag_from_;
  const bool script_ = !o_.script.empty() || o_.headless;
  std::chrono::steady_clock::time_point start_;
  int frame_ = 0;
  bool quit_ = false;
  EditorPointer ptr_;
  InputEdges edges_;
  double scale_ = 1;
  Vec2 offset_;
  bool particle_tool_ = false, show_outlines_ = true;
  double strength_ = 600;
  Selection selected_;
  ParticleRef chosen_;
  int dragging_ = -1;
  std::vector<std::pair<std::string, PaintConfig>> undo_, redo_;
  std::string status_ = "click a region to select it, Shift+click another to merge it in";
  std::string problem_, rendered_key_;
  std::future<PaintPreview> pending_;
  PaintPreview shown_;
  ImageTexture image_tex_, painting_tex_, outlines_tex_;
  PaintEditReport report_;
};

}  // namespace

PaintEditReport run_paint_editor(const PaintEditInputs& in, const FlowEditorOptions& o) {
  return run_in_editor_window(o, [&](WindowBackend& win) {
    PaintEditor editor(in, o, win);
    return editor.run();
  });
}

}  // namespace inkflow
