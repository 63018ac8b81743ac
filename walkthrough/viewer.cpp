#define GL_GLEXT_PROTOTYPES 1
#define GLFW_INCLUDE_GLCOREARB
#include "walkthrough/viewer.h"

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/video_writer.h"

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
#include "walkthrough/scene_gltf.h"
#include "walkthrough/screen_picking.h"
#include "walkthrough/stroke_renderer.h"
#include "walkthrough/window_backend.h"

namespace inkflow {

namespace {

/// What the HUD shows.
struct HudState {
  double fps = 0, frame = 0, fov = 45;
  bool scribble_tool = false;  ///< the O key is live
  bool scribbling = false;
  int scribble_points = 0;
  std::string note;
  std::string camera;      ///< the camera as `inkflow shot` options
  std::string screenshot;  ///< where P saves ("" = P is off)
  std::string recording;   ///< where V records ("" = V is off)
  bool recording_now = false;
  int recorded = 0;  ///< frames recorded so far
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
  ImGui::TextUnformatted(
      "W/S forward/back  A/D left/right  Q/E down/up  drag: look  right-drag: orbit");
  ImGui::TextUnformatted("wheel: field of view  R: reset  F11: full screen  Esc: close");
  if (!h.screenshot.empty()) ImGui::Text("P: screenshot -> %s", h.screenshot.c_str());
  if (!h.recording.empty() && h.recording_now)
    ImGui::Text("V: stop recording (%d frames) -> %s", h.recorded, h.recording.c_str());
  else if (!h.recording.empty())
    ImGui::Text("V: record a video -> %s", h.recording.c_str());
  if (h.scribble_tool) ImGui::TextUnformatted("O: scribble an object");
  ImGui::Text("camera: %s", h.camera.c_str());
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

/// The viewer over a backend: the scene (replaced when a scribble adds an
/// object), the water drawn into the flow plane's texture, the camera, the
/// input (scripted events and the backend's keys and buttons), the scribble
/// tool and the HUD. One call of frame() is one drawn frame.
class Viewer {
 public:
  Viewer(const Scene& scene, const SceneOptions& so, const WaterSource* water,
         const ViewerOptions& o, WindowBackend& win)
      : so_(so),
        water_(water),
        o_(o),
        win_(win),
        shown_(scene),
        renderer_(std::make_unique<SceneRenderer>(shown_, so)),
        base_(camera_from(default_camera(scene, so))),
        cam_(base_, kWalkFraction * std::max(scene.painting.cols, scene.painting.rows) *
                        so.units_per_pixel),
        last_(win.cursor()),
        start_(std::chrono::steady_clock::now()),
        previous_(start_),
        fps_since_(start_) {
    if (water && !scene.water.empty()) {
      const cv::Size fb = win.framebuffer_size();
      const cv::Size ws = water_texture_size(scene, fb.width, fb.height);
      water_tex_ = std::make_unique<WaterTexture>(ws.width, ws.height);
      strokes_ = std::make_unique<StrokeRenderer>(water->painting, water->background,
                                                  water->obstacles, water->ink_share);
      strokes_->set_copy_size(ws.width, ws.height);
    }
    if (water) water_base_ = water->background.clone();
  }
  ~Viewer() {
    if (ahead_.valid()) ahead_.wait();
  }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Runs until the backend closes (Esc, the window, or max_frames).
  ViewerStats run() {
    while (!win_.should_close()) frame();
    stats_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return stats_;
  }

 private:
  /// Walking crosses a fiftieth of the painting's longer side a second.
  static constexpr double kWalkFraction = 0.02;
  static constexpr int kLeftButton = GLFW_KEY_LAST + 1;  ///< InputEdges id of the left button

  /// This frame's input: the keys and clicks the script plays in now.
  struct Input {
    std::vector<int> keys;
    std::vector<Vec2> clicks;  ///< window pixels
  };

  void frame() {
    win_.poll();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - previous_).count();
    previous_ = now;
    Input in = scripted();
    mouse(in);
    place_clicks(in);
    if (!ImGui::GetIO().WantCaptureKeyboard) keys(in, dt);
    const double t = std::chrono::duration<double>(now - start_).count();
    const double f = draw_water(t, dt);
    draw_scene(f);
    // A recording sees the view without the HUD.
    if (recorder_) record_frame();
    hud(f, now);
    if (pressed(GLFW_KEY_P, in) && !o_.screenshot.empty()) screenshot();
    if (pressed(GLFW_KEY_V, in) && !o_.recording.empty() && !o_.kiosk) toggle_recording();
    ++stats_.frames;
    if (o_.max_frames > 0 && stats_.frames >= o_.max_frames) {
      if (!o_.screenshot.empty()) screenshot();
      win_.close();
    }
    if (win_.should_close() && recorder_) toggle_recording();
    win_.swap();
  }

  Input scripted() const {
    Input in;
    for (const auto& e : o_.script)
      if (e.frame == stats_.frames) {
        if (e.kind == ViewerEvent::Kind::kKey)
          in.keys.push_back(e.key);
        else
          in.clicks.push_back(e.position);
      }
    return in;
  }
  bool down(int key, const Input& in) const {
    return win_.key_down(key) || std::find(in.keys.begin(), in.keys.end(), key) != in.keys.end();
  }
  bool pressed(int key, const Input& in) { return edges_.pressed(key, down(key, in)); }

  /// Drag looks, right-drag orbits, the wheel zooms; with the scribble tool
  /// on, a left press is a click.
  void mouse(Input& in) {
    const Vec2 m = win_.cursor();
    const double dx = m.x - last_.x, dy = m.y - last_.y;
    last_ = m;
    const bool left = win_.button_down(GLFW_MOUSE_BUTTON_LEFT);
    const bool left_pressed = edges_.pressed(kLeftButton, left);
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse) return;
    if (scribbling_) {
      if (left_pressed) in.clicks.push_back(m);
    } else if (left) {
      cam_.look(dx, dy);
    } else if (win_.button_down(GLFW_MOUSE_BUTTON_RIGHT)) {
      cam_.orbit(dx, dy);
    }
    cam_.zoom(io.MouseWheel);
  }

  /// Scribble points: each clicked pixel's ray on the painting's plane.
  void place_clicks(const Input& in) {
    if (!scribbling_) return;
    const cv::Size w = win_.window_size(), fb = win_.framebuffer_size();
    for (const Vec2& c : in.clicks) {
      const Vec2 px{c.x * fb.width / std::max(1, w.width), c.y * fb.height / std::max(1, w.height)};
      const auto at =
          screen_to_painting(cam_.camera(), fb.width, fb.height, px, 0.0, so_.units_per_pixel);
      if (at && at->x >= 0 && at->y >= 0 && at->x <= shown_.painting.cols - 1 &&
          at->y <= shown_.painting.rows - 1)
        scribble_.push_back(*at);
      else
        note_ = "that point is off the painting";
    }
  }

  /// WASD/QE walk, R resets, Esc drops a scribble or closes, O toggles the
  /// scribble tool, Backspace undoes a point, Enter cuts the object out, F11
  /// toggles full screen.
  void keys(const Input& in, double dt) {
    auto axis = [&](int plus, int minus) {
      return (down(plus, in) ? 1.0 : 0.0) - (down(minus, in) ? 1.0 : 0.0);
    };
    cam_.walk(axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q),
              axis(GLFW_KEY_W, GLFW_KEY_S), dt);
    if (down(GLFW_KEY_R, in)) cam_.reset();
    const bool esc = pressed(GLFW_KEY_ESCAPE, in);
    if (esc && scribbling_) {
      scribbling_ = false, scribble_.clear(), note_ = "scribble dropped";
    } else if (esc && !o_.kiosk) {
      win_.close();
    }
    if (pressed(GLFW_KEY_O, in) && o_.on_scribble && !o_.kiosk) {
      scribbling_ = !scribbling_;
      scribble_.clear();
      note_ = scribbling_ ? "click round an object; Enter cuts it out, Backspace undoes" : "";
    }
    if (pressed(GLFW_KEY_BACKSPACE, in) && scribbling_ && !scribble_.empty()) scribble_.pop_back();
    if (pressed(GLFW_KEY_ENTER, in) && scribbling_) finish_scribble();
    if (pressed(GLFW_KEY_F11, in)) win_.set_full_screen(!win_.full_screen());
  }

  void finish_scribble() {
    if (scribble_.size() < 3) {
      note_ = "a scribble needs at least 3 points";
      return;
    }
    ScribbleResult res = o_.on_scribble(scribble_);
    note_ = res.message;
    std::fprintf(stderr, "view: %s\n", note_.c_str());
    if (res.scene) {
      shown_ = std::move(*res.scene);
      renderer_ = std::make_unique<SceneRenderer>(shown_, so_);
    }
    scribbling_ = false;
    scribble_.clear();
  }

  /// The water at this moment into the flow plane's texture; returns the
  /// animation frame shown. The meshes are built one frame ahead on a worker
  /// thread while GL draws (on CPU GL, the CPU work and the drawing share the
  /// budget): a frame shows the animation at the time predicted a frame ago.
  double draw_water(double t, double dt) {
    auto wrap = [&](double f) {
      return o_.loop_frames > 0 ? std::fmod(f, static_cast<double>(o_.loop_frames)) : f;
    };
    double f = wrap(t * o_.fps);
    if (o_.max_frames > 0) f = stats_.frames;  // tests: one animation frame per drawn frame
    // Recording: one animation frame per drawn frame, so the video plays
    // at the animation's speed however slowly the view draws.
    if (recorder_) f = wrap(record_from_ + recorder_->frames);
    if (!water_tex_) return f;
    std::vector<StrokeMesh> meshes;
    if (ahead_.valid()) {
      meshes = ahead_.get();
      f = ahead_frame_;
    } else {
      meshes = water_->meshes(f);
    }
    const double step = o_.max_frames > 0 || recorder_ ? 1.0 : std::max(0.0, dt) * o_.fps;
    ahead_frame_ = o_.max_frames > 0 ? stats_.frames + 1 : wrap(f + step);
    ahead_ = std::async(std::launch::async, water_->meshes, ahead_frame_);
    if (water_->texture) {
      water_->texture(f, water_base_);
      strokes_->update_background(water_base_, water_->texture_box);
    }
    water_tex_->bind();
    strokes_->draw(meshes, {0, 0, water_->painting.cols, water_->painting.rows});
    return f;
  }

  void draw_scene(double f) {
    const cv::Size fb = win_.framebuffer_size();
    win_.bind_framebuffer();
    glViewport(0, 0, fb.width, fb.height);
    const std::vector<ObjectPose> poses =
        water_ && water_->poses ? water_->poses(f) : std::vector<ObjectPose>{};
    renderer_->draw(cam_.camera(), fb.width, fb.height, water_tex_ ? water_tex_->texture() : 0,
                    poses);
  }

  void hud(double f, std::chrono::steady_clock::time_point now) {
    ++fps_frames_;
    const double since = std::chrono::duration<double>(now - fps_since_).count();
    if (since >= 0.5) fps_shown_ = fps_frames_ / since, fps_frames_ = 0, fps_since_ = now;
    ImGui_ImplOpenGL3_NewFrame();
    win_.imgui_new_frame();
    ImGui::NewFrame();
    if (!o_.kiosk) {
      // The scribble's points on the screen (window pixels).
      const cv::Size w = win_.window_size(), fb = win_.framebuffer_size();
      std::vector<Vec2> marks;
      const double sx = static_cast<double>(w.width) / std::max(1, fb.width),
                   sy = static_cast<double>(w.height) / std::max(1, fb.height);
      for (const Vec2& p : scribbling_ ? scribble_ : Polyline{})
        if (const auto q =
                painting_to_screen(cam_.camera(), fb.width, fb.height, p, 0.0, so_.units_per_pixel))
          marks.push_back({q->x * sx, q->y * sy});
      const SceneCamera c = cam_.camera();
      char camera[160];
      std::snprintf(camera, sizeof(camera), "--camera %.3f,%.3f,%.3f,%.3f,%.3f,%.3f --fov %.0f",
                    c.position[0], c.position[1], c.position[2], c.target[0], c.target[1],
                    c.target[2], c.fov_deg);
      draw_hud({fps_shown_, f, cam_.fov(), static_cast<bool>(o_.on_scribble), scribbling_,
                static_cast<int>(scribble_.size()), note_, camera, o_.screenshot, o_.recording,
                static_cast<bool>(recorder_), recorder_ ? recorder_->frames : 0},
               marks);
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }

  /// V: starts a recording of the view (H.264, or what the path's
  /// extension says) or finishes it; the file appears when it is finished.
  void toggle_recording() {
    if (recorder_) {
      try {
        recorder_->writer.finish();
        recorder_->outputs.commit();
        note_ = "recorded " + std::to_string(recorder_->frames) + " frames -> " + o_.recording;
      } catch (const std::exception& e) {
        note_ = std::string("recording failed: ") + e.what();
      }
      std::fprintf(stderr, "view: %s\n", note_.c_str());
      recorder_.reset();
      return;
    }
    try {
      const cv::Size fb = win_.framebuffer_size();
      recorder_ = std::make_unique<Recorder>(o_.recording, fb.width & ~1, fb.height & ~1, o_.fps);
      record_from_ = ahead_frame_;
      note_ = "recording -> " + o_.recording;
    } catch (const std::exception& e) {
      recorder_.reset();
      note_ = std::string("cannot record: ") + e.what();
      std::fprintf(stderr, "view: %s\n", note_.c_str());
    }
  }

  void record_frame() {
    const cv::Size fb = win_.framebuffer_size();
    const cv::Mat img = read_window(fb.width, fb.height);
    const cv::Rect r(0, 0, recorder_->width, recorder_->height);
    if (img.cols < r.width || img.rows < r.height) return;  // the window shrank
    try {
      recorder_->writer.write(img(r).clone());
      ++recorder_->frames;
    } catch (const std::exception& e) {
      note_ = std::string("recording failed: ") + e.what();
      recorder_.reset();
    }
  }

  /// A recording in progress: the file is written beside its path and
  /// renamed onto it when finished.
  struct Recorder {
    Recorder(const std::string& path, int w, int h, double fps)
        : width(w),
          height(h),
          writer(outputs.add(path), video_format_for_path(path), {w, h, fps, 0, false}) {}
    int width, height;
    OutputSet outputs;
    VideoWriter writer;
    int frames = 0;
  };

  void screenshot() const {
    const cv::Size fb = win_.framebuffer_size();
    write_image(o_.screenshot, read_window(fb.width, fb.height));
  }

  const SceneOptions& so_;
  const WaterSource* water_;
  const ViewerOptions& o_;
  WindowBackend& win_;
  Scene shown_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<WaterTexture> water_tex_;
  std::unique_ptr<StrokeRenderer> strokes_;
  cv::Mat water_base_;
  SceneCamera base_;
  CameraController cam_;
  InputEdges edges_;  ///< every key's and button's presses
  Vec2 last_;         ///< the cursor at the previous frame
  std::chrono::steady_clock::time_point start_, previous_, fps_since_;
  double fps_shown_ = 0;
  int fps_frames_ = 0;
  bool scribbling_ = false;  ///< the scribble tool is on
  Polyline scribble_;
  std::string note_;
  std::unique_ptr<Recorder> recorder_;          ///< V's recording, while it runs
  double record_from_ = 0;                      ///< the animation frame it began at
  std::future<std::vector<StrokeMesh>> ahead_;  ///< the next frame's meshes
  double ahead_frame_ = 0;
  ViewerStats stats_;
};

}  // namespace

ViewerStats run_viewer(const Scene& scene, const SceneOptions& so, const WaterSource* water,
                       const ViewerOptions& o) {
  ImGuiRun imgui;  // destroyed last: the backend shuts its ImGui platform side down first
  std::unique_ptr<WindowBackend> win;
  if (o.headless)
    win = make_headless_window(o.width, o.height);
  else
    win = make_glfw_window(WindowSpec{o.width, o.height, o.kiosk, o.title});
  ImGui_ImplOpenGL3_Init("#version 330 core");
  struct OpenGl3Shutdown {
    ~OpenGl3Shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
  } imgui_gl;
  Viewer viewer(scene, so, water, o, *win);
  return viewer.run();
}

}  // namespace inkflow
