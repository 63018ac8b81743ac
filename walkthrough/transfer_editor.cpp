#include "walkthrough/transfer_editor.h"

#include "walkthrough/editor_frame.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>

#include "core/error.h"
#include "core/image_io.h"
#include "core/transfer/stroke_transform.h"
#include "walkthrough/camera_controller.h"

namespace inkflow {

namespace {

using Kind = EditorEvent::Kind;

/// What undo and redo step through.
struct Layout {
  std::vector<int> groups;  ///< picked ids, sorted
  std::vector<TransferPlaceSpec> places;
  bool operator==(const Layout& o) const {
    if (groups != o.groups || places.size() != o.places.size()) return false;
    for (std::size_t k = 0; k < places.size(); ++k)
      if (!(places[k].at == o.places[k].at) || places[k].scale != o.places[k].scale ||
          places[k].angle_deg != o.places[k].angle_deg)
        return false;
    return true;
  }
};

class TransferEditor {
 public:
  TransferEditor(const TransferEditInputs& in, const FlowEditorOptions& o, WindowBackend& win)
      : in_(in), o_(o), win_(win), start_(std::chrono::steady_clock::now()) {
    INKFLOW_CHECK(!in.source.empty() && !in.target.empty());
    source_tex_.upload(in.source);
    target_tex_.upload(in.target);
    fit();
    // The source panel shows the groups' part of the source: their boxes'
    // union with half of it again round it.
    cv::Rect u;
    for (const GroupTile& t : in.tiles) u = u.empty() ? t.box : (u | t.box);
    if (u.empty()) u = cv::Rect(0, 0, in.source.cols, in.source.rows);
    u.x -= u.width / 4, u.y -= u.height / 4, u.width += u.width / 2, u.height += u.height / 2;
    // At least a third of the source's height, so a thin lake is not a sliver.
    const int min_h = std::min(in.source.rows, std::max(u.height, in.source.rows / 3));
    u.y -= (min_h - u.height) / 2, u.height = min_h;
    crop_ = u & cv::Rect(0, 0, in.source.cols, in.source.rows);
  }

  TransferEditReport run() {
    while (!win_.should_close()) frame();
    report_.run.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    report_.groups = now_.groups;
    report_.places = now_.places;
    report_.composite = composite_;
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
    refresh();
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

  // The target in the window (right of the groups panel).
  void fit() {
    const cv::Size w = win_.window_size();
    const double left = 340, m = 16;
    scale_ = std::max(1e-3, std::min((w.width - left - 2 * m) / in_.target.cols,
                                     (w.height - 90 - 2 * m) / in_.target.rows));
    offset_ = {left + (w.width - left - scale_ * in_.target.cols) / 2,
               m + (w.height - 90 - 2 * m - scale_ * in_.target.rows) / 2};
  }
  Vec2 to_window(const Vec2& p) const { return offset_ + p * scale_; }
  Vec2 to_target(const Vec2& w) const { return (w - offset_) / scale_; }

  void note(const std::string& n) {
    status_ = n;
    report_.run.notes.push_back(n);
  }

  /// Makes next the layout (an undoable step) when it differs.
  void change(const std::string& label, const Layout& next) {
    if (next == now_) return;
    undo_.push_back({label, now_});
    redo_.clear();
    now_ = next;
    note(label);
  }

  void panel(const std::string& name, const nlohmann::json& v) {
    auto need = [&](bool ok) {
      if (!ok) note("panel " + name + ": bad value " + v.dump());
      return ok;
    };
    if (name == "group") {
      if (!need(v.is_number_integer())) return;
      const int id = v.get<int>();
      if (id < 0 || id >= static_cast<int>(in_.tiles.size())) {
        note("no group " + std::to_string(id));
        return;
      }
      toggle_group(id);
    } else if (name == "tool") {
      if (need(v == "place" || v == "move")) placing_ = v == "place";
    } else if (name == "select") {
      if (need(v.is_number_integer() && v.get<int>() >= 0 &&
               v.get<int>() < static_cast<int>(now_.places.size())))
        selected_ = v.get<int>();
    } else if (name == "scale" || name == "angle") {
      if (selected_ < 0 || selected_ >= static_cast<int>(now_.places.size())) {
        note("select a place first");
        return;
      }
      if (!need(v.is_number())) return;
      const double x = v.get<double>();
      if (name == "scale" && !need(x >= 0.1 && x <= 10)) return;
      if (name == "angle" && !need(std::abs(x) <= 360)) return;
      Layout next = now_;
      (name == "scale" ? next.places[selected_].scale : next.places[selected_].angle_deg) = x;
      change(name, next);
    } else if (name == "delete") {
      if (selected_ < 0 || selected_ >= static_cast<int>(now_.places.size())) return;
      Layout next = now_;
      next.places.erase(next.places.begin() + selected_);
      selected_ = -1;
      change("place deleted", next);
    } else if (name == "undo") {
      if (undo_.empty()) return;
      redo_.push_back({undo_.back().first, now_});
      now_ = undo_.back().second;
      undo_.pop_back();
      selected_ = std::min<int>(selected_, static_cast<int>(now_.places.size()) - 1);
      note("undone");
    } else if (name == "redo") {
      if (redo_.empty()) return;
      undo_.push_back({redo_.back().first, now_});
      now_ = redo_.back().second;
      redo_.pop_back();
      note("redone");
    } else if (name == "write") {
      write();
    } else if (name == "quit") {
      quit_ = true;
    } else {
      note("no panel " + name);
    }
  }

  void toggle_group(int id) {
    Layout next = now_;
    auto it = std::find(next.groups.begin(), next.groups.end(), id);
    const bool picked = it == next.groups.end();
    if (picked)
      next.groups.insert(std::upper_bound(next.groups.begin(), next.groups.end(), id), id);
    else
      next.groups.erase(it);
    change((picked ? "group " : "dropped group ") + std::to_string(id), next);
  }

  void write() {
    if (now_.groups.empty() || now_.places.empty()) {
      note("pick a group and place it first");
      return;
    }
    try {
      note(in_.write(now_.groups, now_.places));
      ++report_.writes;
    } catch (const std::exception& e) {
      note(std::string("write failed: ") + e.what());
    }
  }

  void key(const std::string& k, bool ctrl, bool shift) {
    if (ctrl && k == "z" && !shift) panel("undo", {});
    if (ctrl && ((k == "z" && shift) || k == "y")) panel("redo", {});
    if (ctrl && k == "s") panel("write", {});
    if (k == "delete" || k == "backspace") panel("delete", {});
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

  /// Place: a click adds a place there. Move: a drag from near a place's
  /// centre moves it (the release is the undoable step); a click selects.
  /// The wheel over a selected place scales it, with Shift rotates it.
  void canvas_input(bool canvas) {
    const bool pressed = ptr_.left && !ptr_.prev_left, released = !ptr_.left && ptr_.prev_left;
    // To a hundredth of a pixel: the window's pixels cannot say more.
    const Vec2 q = to_target(ptr_.mouse);
    const Vec2 p{std::round(q.x * 100) / 100, std::round(q.y * 100) / 100};
    if (pressed && canvas) {
      const int near = place_near(ptr_.mouse);
      if (placing_ && near < 0) {
        if (now_.groups.empty()) {
          note("pick a group on the source first");
          return;
        }
        Layout next = now_;
        next.places.push_back({p, 1.0, 0.0});
        selected_ = static_cast<int>(next.places.size()) - 1;
        change("place", next);
        return;
      }
      if (near >= 0) {
        selected_ = near;
        dragging_ = near;
        drag_from_ = now_;
      }
    }
    if (dragging_ >= 0 && (ptr_.left || released))
      now_.places[dragging_].at = p;  // live; the release records it
    if (dragging_ >= 0 && released) {
      Layout moved = now_;
      now_ = drag_from_;
      change("moved", moved);
      dragging_ = -1;
    }
    if (ptr_.wheel != 0 && canvas && selected_ >= 0 &&
        selected_ < static_cast<int>(now_.places.size())) {
      Layout next = now_;
      auto& q = next.places[selected_];
      if (ImGui::GetIO().KeyShift)
        q.angle_deg += 5 * ptr_.wheel;
      else
        q.scale = std::clamp(q.scale * std::pow(1.05, ptr_.wheel), 0.1, 10.0);
      change("scale / angle", next);
    }
  }

  int place_near(const Vec2& window) const {
    int best = -1;
    double d = 14;
    for (std::size_t k = 0; k < now_.places.size(); ++k) {
      const double e = norm(to_window(now_.places[k].at) - window);
      if (e < d) d = e, best = static_cast<int>(k);
    }
    return best;
  }

  /// The composite of what is shown now (in the frame: the blend of a few
  /// groups takes milliseconds).
  void refresh() {
    if (previewed_ && now_ == shown_) return;
    previewed_ = true;
    shown_ = now_;
    if (now_.groups.empty() || now_.places.empty()) {
      composite_.release();
      target_tex_.upload(in_.target);
      return;
    }
    try {
      composite_ = in_.preview(now_.groups, now_.places);
      target_tex_.upload(composite_);
      ++report_.run.updates;
      problem_.clear();
    } catch (const std::exception& e) {
      problem_ = e.what();
    }
  }

  /// The picked groups' footprint boxes under a place (target pixels).
  std::vector<Polyline> footprints(const TransferPlaceSpec& q) const {
    Vec2 about{0, 0};
    double area = 0;
    for (int id : now_.groups) {
      const GroupTile& t = in_.tiles[id];
      about = about + t.omega_area * t.centre, area += t.omega_area;
    }
    std::vector<Polyline> out;
    if (area <= 0) return out;
    const Similarity s{about * (1.0 / area), q.at, q.scale, q.angle_deg};
    for (int id : now_.groups) {
      const cv::Rect& b = in_.tiles[id].box;
      Polyline box;
      for (const Vec2& c : {Vec2(b.x, b.y), Vec2(b.x + b.width, b.y),
                            Vec2(b.x + b.width, b.y + b.height), Vec2(b.x, b.y + b.height)})
        box.push_back(s.apply(c));
      out.push_back(box);
    }
    return out;
  }

  void draw_canvas() {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    dl->AddImage(target_tex_.id(), iv(to_window({0, 0})),
                 iv(to_window({static_cast<double>(in_.target.cols),
                               static_cast<double>(in_.target.rows)})));
    for (std::size_t k = 0; k < now_.places.size(); ++k) {
      const bool sel = static_cast<int>(k) == selected_;
      const ImU32 col = sel ? IM_COL32(255, 230, 0, 255) : IM_COL32(120, 255, 120, 255);
      for (const Polyline& box : footprints(now_.places[k])) {
        std::vector<ImVec2> pts;
        for (const Vec2& c : box) pts.push_back(iv(to_window(c)));
        dl->AddPolyline(pts.data(), 4, col, ImDrawFlags_Closed, sel ? 2.0f : 1.0f);
      }
      const Vec2 c = to_window(now_.places[k].at);
      dl->AddCircle(iv(c), 8, col, 24, 2);
      dl->AddLine(iv(c - Vec2{5, 0}), iv(c + Vec2{5, 0}), col, 2);
      dl->AddLine(iv(c - Vec2{0, 5}), iv(c + Vec2{0, 5}), col, 2);
    }
  }

  void panels() {
    const cv::Size ws = win_.window_size();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(324, static_cast<float>(ws.height) - 100), ImGuiCond_Always);
    ImGui::Begin("Source groups", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    ImGui::TextUnformatted("click a group to pick or drop it");
    const float tw = 300, th = tw * crop_.height / static_cast<float>(crop_.width);
    const ImVec2 at0 = ImGui::GetCursorScreenPos();
    const float sw = static_cast<float>(in_.source.cols), sh = static_cast<float>(in_.source.rows);
    ImGui::Image(source_tex_.id(), ImVec2(tw, th), ImVec2(crop_.x / sw, crop_.y / sh),
                 ImVec2((crop_.x + crop_.width) / sw, (crop_.y + crop_.height) / sh));
    const double k = tw / crop_.width;
    // Source pixel (0, 0) in the window: the crop's corner at the image's.
    const ImVec2 at(at0.x - static_cast<float>(crop_.x * k),
                    at0.y - static_cast<float>(crop_.y * k));
    if (ImGui::IsItemClicked()) {
      const ImVec2 m = ImGui::GetIO().MousePos;
      const Vec2 sp{(m.x - at.x) / k, (m.y - at.y) / k};
      const int id = tile_at(sp);
      if (id >= 0)
        toggle_group(id);
      else
        note("no group there");
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(at0, ImVec2(at0.x + tw, at0.y + th), true);
    for (const GroupTile& t : in_.tiles) {
      const bool picked = std::binary_search(now_.groups.begin(), now_.groups.end(), t.id);
      const ImVec2 a(at.x + static_cast<float>(t.box.x * k),
                     at.y + static_cast<float>(t.box.y * k));
      const ImVec2 b(at.x + static_cast<float>((t.box.x + t.box.width) * k),
                     at.y + static_cast<float>((t.box.y + t.box.height) * k));
      dl->AddRect(a, b, picked ? IM_COL32(255, 230, 0, 255) : IM_COL32(255, 255, 255, 90), 0, 0,
                  picked ? 2.0f : 1.0f);
    }
    dl->PopClipRect();
    ImGui::Text("%zu groups, %zu picked", in_.tiles.size(), now_.groups.size());
    ImGui::Separator();
    if (ImGui::RadioButton("place", placing_)) panel("tool", "place");
    ImGui::SameLine();
    if (ImGui::RadioButton("move", !placing_)) panel("tool", "move");
    if (selected_ >= 0 && selected_ < static_cast<int>(now_.places.size())) {
      float sc = static_cast<float>(now_.places[selected_].scale),
            an = static_cast<float>(now_.places[selected_].angle_deg);
      ImGui::SliderFloat("scale", &sc, 0.1f, 4.f);
      if (ImGui::IsItemDeactivatedAfterEdit()) panel("scale", sc);
      ImGui::SliderFloat("angle", &an, -180.f, 180.f);
      if (ImGui::IsItemDeactivatedAfterEdit()) panel("angle", an);
      if (ImGui::Button("Delete place")) panel("delete", {});
    }
    ImGui::Text("%zu places", now_.places.size());
    if (!problem_.empty()) ImGui::TextWrapped("%s", problem_.c_str());
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(8, static_cast<float>(ws.height) - 74), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ws.width) - 16, 0), ImGuiCond_Always);
    ImGui::Begin("Transfer", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar);
    ImGui::BeginDisabled(undo_.empty());
    if (ImGui::Button("Undo")) panel("undo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(redo_.empty());
    if (ImGui::Button("Redo")) panel("redo", {});
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Write transfer project")) panel("write", {});
    ImGui::SameLine();
    ImGui::TextUnformatted(status_.c_str());
    ImGui::End();
  }

  /// The group whose footprint holds source point p (the smallest), or -1.
  int tile_at(const Vec2& p) const {
    int best = -1;
    double area = 1e300;
    for (const GroupTile& t : in_.tiles) {
      const int x = static_cast<int>(p.x) - t.box.x, y = static_cast<int>(p.y) - t.box.y;
      if (x < 0 || y < 0 || x >= t.omega.cols || y >= t.omega.rows) continue;
      if (t.omega.at<uchar>(y, x) && t.omega_area < area) area = t.omega_area, best = t.id;
    }
    return best;
  }

  const TransferEditInputs& in_;
  const FlowEditorOptions& o_;
  WindowBackend& win_;
  const bool script_ = !o_.script.empty() || o_.headless;
  std::chrono::steady_clock::time_point start_;
  int frame_ = 0;
  bool quit_ = false;
  EditorPointer ptr_;
  InputEdges edges_;
  double scale_ = 1;
  Vec2 offset_;
  bool placing_ = true;
  int selected_ = -1, dragging_ = -1;
  Layout now_, shown_, drag_from_;
  bool previewed_ = false;
  std::vector<std::pair<std::string, Layout>> undo_, redo_;
  std::string status_ = "pick groups on the source, then click the target to place them";
  std::string problem_;
  cv::Mat composite_;
  cv::Rect crop_;  ///< the part of the source its panel shows
  ImageTexture source_tex_, target_tex_;
  TransferEditReport report_;
};

}  // namespace

TransferEditReport run_transfer_editor(const TransferEditInputs& in, const FlowEditorOptions& o) {
  for (std::size_t k = 0; k < in.tiles.size(); ++k)
    INKFLOW_CHECK(in.tiles[k].id == static_cast<int>(k));
  return run_in_editor_window(o, [&](WindowBackend& win) {
    TransferEditor editor(in, o, win);
    return editor.run();
  });
}

}  // namespace inkflow
