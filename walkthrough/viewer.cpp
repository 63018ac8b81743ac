#define GL_GLEXT_PROTOTYPES 1
#define GLFW_INCLUDE_GLCOREARB
#include "walkthrough/viewer.h"

#include "core/image_io.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/camera_controller.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/scene_gltf.h"
#include "walkthrough/screen_picking.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow {

namespace {

cv::Mat read_window(int w, int h) {
  cv::Mat rgba(h, w, CV_8UC4), bgr;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::flip(rgba, rgba, 0);
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

/// What the HUD shows.
struct HudState {
  double fps = 0, frame = 0, fov = 45;
  bool scribble_tool = false;  ///< the O key is live
  bool scribbling = false;
  int scribble_points = 0;
  std::string note;
};

/// The HUD (ImGui, between NewFrame and Render): the frame rate, the frame,
/// the field of view, the keys, the scribble tool's state and note, and the
/// scribble's points (window pixels) joined into a closed line.
void draw_hud(const HudState& h, const std::vector<Vec2>& marks) {
  ImGui::SetNextWindowPos(ImVec2(8, 8));
  ImGui::Begin("inkflow", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoBackground);
  ImGui::Text("%.0f fps  frame %.0f  fov %.0f", h.fps, h.frame, h.fov);
  ImGui::Text("WASD/QE move, drag look, right-drag orbit, R reset, P shot%s",
              h.scribble_tool ? ", O scribble an object" : "");
  if (h.scribbling) ImGui::Text("scribble: %d points", h.scribble_points);
  if (!h.note.empty()) ImGui::TextUnformatted(h.note.c_str());
  ImGui::End();
  if (marks.empty()) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  std::vector<ImVec2> pts;
  for (const Vec2& m : marks) pts.emplace_back(static_cast<float>(m.x), static_cast<float>(m.y));
  if (pts.size() >= 2)
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(220, 40, 40, 255),
                    pts.size() >= 3 ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
  for (const ImVec2& q : pts) dl->AddCircleFilled(q, 4.0f, IM_COL32(220, 40, 40, 255));
}

/// Where the viewer draws and what input it reads: a GLFW window, or
/// headless (an offscreen EGL context, input only from the script).
class ViewerBackend {
 public:
  virtual ~ViewerBackend() = default;
  virtual bool should_close() const = 0;
  virtual void close() = 0;
  virtual void poll() = 0;
  virtual bool key_down(int key) const = 0;        ///< GLFW key codes
  virtual bool button_down(int button) const = 0;  ///< GLFW mouse buttons
  virtual Vec2 cursor() const = 0;                 ///< window pixels
  virtual cv::Size window_size() const = 0;
  virtual cv::Size framebuffer_size() const = 0;
  /// Binds the frame's framebuffer as the draw target.
  virtual void bind_framebuffer() const = 0;
  virtual void swap() = 0;
  virtual void set_full_screen(bool full) = 0;
  /// ImGui's platform side of a new frame.
  virtual void imgui_new_frame() = 0;
  virtual bool full_screen() const = 0;
};

class GlfwBackend final : public ViewerBackend {
 public:
  explicit GlfwBackend(const ViewerOptions& o) : o_(o) {
    if (!glfwInit())
      throw ProcessingError("viewer: GLFW cannot start (no display? try xvfb-run or --headless)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWmonitor* monitor = o.kiosk ? glfwGetPrimaryMonitor() : nullptr;
    int W = o.width, H = o.height;
    if (monitor) {
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      W = mode->width, H = mode->height;
    }
    win_ = glfwCreateWindow(W, H, o.title.c_str(), monitor, nullptr);
    if (!win_) {
      glfwTerminate();
      throw ProcessingError(
          "viewer: no OpenGL 3.3 core window (no display? try xvfb-run or --headless)");
    }
    full_ = monitor != nullptr;
    glfwMakeContextCurrent(win_);
    glfwSwapInterval(0);
    ImGui_ImplGlfw_InitForOpenGL(win_, true);
  }
  ~GlfwBackend() override {
    ImGui_ImplGlfw_Shutdown();
    glfwDestroyWindow(win_);
    glfwTerminate();
  }
  bool should_close() const override { return glfwWindowShouldClose(win_); }
  void close() override { glfwSetWindowShouldClose(win_, GLFW_TRUE); }
  void poll() override { glfwPollEvents(); }
  bool key_down(int key) const override { return glfwGetKey(win_, key) == GLFW_PRESS; }
  bool button_down(int b) const override { return glfwGetMouseButton(win_, b) == GLFW_PRESS; }
  Vec2 cursor() const override {
    double x = 0, y = 0;
    glfwGetCursorPos(win_, &x, &y);
    return {x, y};
  }
  cv::Size window_size() const override {
    int w = 0, h = 0;
    glfwGetWindowSize(win_, &w, &h);
    return {w, h};
  }
  cv::Size framebuffer_size() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(win_, &w, &h);
    return {w, h};
  }
  void bind_framebuffer() const override { glBindFramebuffer(GL_FRAMEBUFFER, 0); }
  void swap() override { glfwSwapBuffers(win_); }
  void set_full_screen(bool full) override {
    full_ = full;
    GLFWmonitor* m = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = m ? glfwGetVideoMode(m) : nullptr;
    if (full && mode)
      glfwSetWindowMonitor(win_, m, 0, 0, mode->width, mode->height, mode->refreshRate);
    else
      glfwSetWindowMonitor(win_, nullptr, 40, 40, o_.width, o_.height, 0);
  }
  bool full_screen() const override { return full_; }
  void imgui_new_frame() override { ImGui_ImplGlfw_NewFrame(); }

 private:
  const ViewerOptions& o_;
  GLFWwindow* win_ = nullptr;
  bool full_ = false;
};

/// No display: Mesa's EGL surfaceless context (as `inkflow shot` uses), a
/// width x height framebuffer, no physical input (the script plays it in).
class HeadlessBackend final : public ViewerBackend {
 public:
  explicit HeadlessBackend(const ViewerOptions& o) : gl_(o.width, o.height) { gl_.bind(); }
  bool should_close() const override { return closed_; }
  void close() override { closed_ = true; }
  void poll() override {}
  bool key_down(int) const override { return false; }
  bool button_down(int) const override { return false; }
  Vec2 cursor() const override { return {0, 0}; }
  cv::Size window_size() const override { return {gl_.width(), gl_.height()}; }
  cv::Size framebuffer_size() const override { return window_size(); }
  void bind_framebuffer() const override { gl_.bind(); }
  void swap() override { gl_.finish(); }
  void set_full_screen(bool) override {}
  bool full_screen() const override { return false; }
  void imgui_new_frame() override {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(gl_.width()), static_cast<float>(gl_.height()));
    io.DeltaTime = 1.0f / 30.0f;
  }

 private:
  HeadlessGlContext gl_;
  bool closed_ = false;
};

/// ImGui's context and its OpenGL renderer for the run (created after the
/// backend's context is current; the backend's platform side is its own).
struct ImGuiRun {
  ImGuiRun() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
  }
  ~ImGuiRun() { ImGui::DestroyContext(); }
};

}  // namespace

ViewerStats run_viewer(const Scene& scene, const SceneOptions& so, const WaterSource* water,
                       const ViewerOptions& o) {
  ImGuiRun imgui;  // destroyed last: the backend shuts its ImGui platform side down first
  std::unique_ptr<ViewerBackend> win;
  if (o.headless)
    win = std::make_unique<HeadlessBackend>(o);
  else
    win = std::make_unique<GlfwBackend>(o);
  const int W = win->framebuffer_size().width, H = win->framebuffer_size().height;
  ImGui_ImplOpenGL3_Init("#version 330 core");
  struct OpenGl3Shutdown {
    ~OpenGl3Shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
  } imgui_gl;
  ViewerStats stats;
  {
    Scene shown = scene;  // replaced when a scribble adds an object
    auto renderer = std::make_unique<SceneRenderer>(shown, so);
    std::unique_ptr<WaterTexture> water_tex;
    std::unique_ptr<StrokeRenderer> strokes;
    if (water && !scene.water.empty()) {
      const cv::Size ws = water_texture_size(scene, W, H);
      water_tex = std::make_unique<WaterTexture>(ws.width, ws.height);
      strokes = std::make_unique<StrokeRenderer>(water->painting, water->background,
                                                 water->obstacles, water->ink_share);
      strokes->set_copy_size(ws.width, ws.height);
    }
    cv::Mat water_base = water ? water->background.clone() : cv::Mat();
    const SceneCamera base = camera_from(default_camera(scene, so));
    // Walking crosses a fiftieth of the painting's longer side a second.
    constexpr double kWalkFraction = 0.02;
    const double speed = kWalkFraction * std::max(scene.painting.cols, scene.painting.rows) *
                         so.units_per_pixel;  // scene units a second
    CameraController cam(base, speed);
    InputEdges edges;  // every key's and button's presses
    Vec2 last = win->cursor();
    const auto start = std::chrono::steady_clock::now();
    auto previous = start;
    double fps_shown = 0;
    int fps_frames = 0;
    auto fps_since = start;
    // The scribble tool.
    bool scribbling = false;
    Polyline scribble;
    std::string note;
    constexpr int kLeftButton = GLFW_KEY_LAST + 1;  // InputEdges id of the left mouse button
    std::future<std::vector<StrokeMesh>> ahead;     // the next frame's meshes
    double ahead_frame = 0;
    while (!win->should_close()) {
      win->poll();
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - previous).count();
      previous = now;
      const double t = std::chrono::duration<double>(now - start).count();
      ImGuiIO& io = ImGui::GetIO();
      // Events played in this frame (tests, tours).
      std::vector<int> keys_now;
      std::vector<Vec2> clicks;
      for (const auto& e : o.script)
        if (e.frame == stats.frames) {
          if (e.kind == ViewerEvent::Kind::kKey)
            keys_now.push_back(e.key);
          else
            clicks.push_back(e.position);
        }
      auto down = [&](int key) {
        return win->key_down(key) ||
               std::find(keys_now.begin(), keys_now.end(), key) != keys_now.end();
      };
      auto pressed = [&](int key) { return edges.pressed(key, down(key)); };
      const int ww = win->window_size().width, wh = win->window_size().height;
      const int fbw = win->framebuffer_size().width, fbh = win->framebuffer_size().height;
      // Camera controls.
      const Vec2 mouse = win->cursor();
      const double mx = mouse.x, my = mouse.y, ddx = mx - last.x, ddy = my - last.y;
      last = mouse;
      const bool left = win->button_down(GLFW_MOUSE_BUTTON_LEFT);
      const bool left_pressed = edges.pressed(kLeftButton, left);
      if (!io.WantCaptureMouse) {
        if (scribbling) {
          if (left_pressed) clicks.push_back({mx, my});
        } else if (left) {
          cam.look(ddx, ddy);
        } else if (win->button_down(GLFW_MOUSE_BUTTON_RIGHT)) {
          cam.orbit(ddx, ddy);
        }
        cam.zoom(io.MouseWheel);
      }
      // Scribble points: the clicked pixel's ray on the painting's plane.
      if (scribbling)
        for (const Vec2& c : clicks) {
          const Vec2 px{c.x * fbw / std::max(1, ww), c.y * fbh / std::max(1, wh)};
          const auto at = screen_to_painting(cam.camera(), fbw, fbh, px, 0.0, so.units_per_pixel);
          if (at && at->x >= 0 && at->y >= 0 && at->x <= shown.painting.cols - 1 &&
              at->y <= shown.painting.rows - 1)
            scribble.push_back(*at);
          else
            note = "that point is off the painting";
        }
      if (!io.WantCaptureKeyboard) {
        auto axis = [&](int plus, int minus) {
          return (down(plus) ? 1.0 : 0.0) - (down(minus) ? 1.0 : 0.0);
        };
        cam.walk(axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q),
                 axis(GLFW_KEY_W, GLFW_KEY_S), dt);
        if (down(GLFW_KEY_R)) cam.reset();
        const bool esc = pressed(GLFW_KEY_ESCAPE);
        if (esc && scribbling) {
          scribbling = false, scribble.clear(), note = "scribble dropped";
        } else if (esc && !o.kiosk) {
          win->close();
        }
        if (pressed(GLFW_KEY_O) && o.on_scribble && !o.kiosk) {
          scribbling = !scribbling;
          scribble.clear();
          note = scribbling ? "click round an object; Enter cuts it out, Backspace undoes" : "";
        }
        if (pressed(GLFW_KEY_BACKSPACE) && scribbling && !scribble.empty()) scribble.pop_back();
        if (pressed(GLFW_KEY_ENTER) && scribbling) {
          if (scribble.size() < 3) {
            note = "a scribble needs at least 3 points";
          } else {
            ScribbleResult res = o.on_scribble(scribble);
            note = res.message;
            std::fprintf(stderr, "view: %s\n", note.c_str());
            if (res.scene) {
              shown = std::move(*res.scene);
              renderer = std::make_unique<SceneRenderer>(shown, so);
            }
            scribbling = false;
            scribble.clear();
          }
        }
        if (pressed(GLFW_KEY_F11)) win->set_full_screen(!win->full_screen());
      }
      // The water at this moment, then the scene.
      // The meshes are built one frame ahead on a worker thread while GL
      // draws (on CPU GL, the CPU work and the drawing share the budget): a
      // frame shows the animation at the time predicted for it a frame ago.
      auto wrap = [&](double f) {
        return o.loop_frames > 0 ? std::fmod(f, static_cast<double>(o.loop_frames)) : f;
      };
      double frame = wrap(t * o.fps);
      if (o.max_frames > 0) frame = stats.frames;  // tests: one animation frame per drawn frame
      std::vector<StrokeMesh> meshes;
      if (water_tex) {
        if (ahead.valid()) {
          meshes = ahead.get();
          frame = ahead_frame;
        } else {
          meshes = water->meshes(frame);
        }
        const double step = o.max_frames > 0 ? 1.0 : std::max(0.0, dt) * o.fps;
        ahead_frame = o.max_frames > 0 ? stats.frames + 1 : wrap(frame + step);
        ahead = std::async(std::launch::async, water->meshes, ahead_frame);
        if (water->texture) {
          water->texture(frame, water_base);
          strokes->update_background(water_base, water->texture_box);
        }
        water_tex->bind();
        strokes->draw(meshes, {0, 0, water->painting.cols, water->painting.rows});
      }
      const int fw = win->framebuffer_size().width, fh = win->framebuffer_size().height;
      win->bind_framebuffer();
      glViewport(0, 0, fw, fh);
      const std::vector<ObjectPose> poses =
          water && water->poses ? water->poses(frame) : std::vector<ObjectPose>{};
      renderer->draw(cam.camera(), fw, fh, water_tex ? water_tex->texture() : 0, poses);
      // HUD.
      ++fps_frames;
      const double since = std::chrono::duration<double>(now - fps_since).count();
      if (since >= 0.5) fps_shown = fps_frames / since, fps_frames = 0, fps_since = now;
      ImGui_ImplOpenGL3_NewFrame();
      win->imgui_new_frame();
      ImGui::NewFrame();
      if (!o.kiosk) {
        // The scribble's points on the screen (window pixels).
        std::vector<Vec2> marks;
        const double sx = static_cast<double>(ww) / std::max(1, fw),
                     sy = static_cast<double>(wh) / std::max(1, fh);
        for (const Vec2& p : scribbling ? scribble : Polyline{})
          if (const auto q = painting_to_screen(cam.camera(), fw, fh, p, 0.0, so.units_per_pixel))
            marks.push_back({q->x * sx, q->y * sy});
        draw_hud({fps_shown, frame, cam.fov(), static_cast<bool>(o.on_scribble), scribbling,
                  static_cast<int>(scribble.size()), note},
                 marks);
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (pressed(GLFW_KEY_P) && !o.screenshot.empty())
        write_image(o.screenshot, read_window(fw, fh));
      ++stats.frames;
      if (o.max_frames > 0 && stats.frames >= o.max_frames) {
        if (!o.screenshot.empty()) write_image(o.screenshot, read_window(fw, fh));
        win->close();
      }
      win->swap();
    }
    if (ahead.valid()) ahead.wait();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return stats;
}

}  // namespace inkflow
