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

}  // namespace

ViewerStats run_viewer(const Scene& scene, const SceneOptions& so, const WaterSource* water,
                       const ViewerOptions& o) {
  if (!glfwInit()) throw ProcessingError("viewer: GLFW cannot start (no display? try xvfb-run)");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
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
  GLFWwindow* win = glfwCreateWindow(W, H, o.title.c_str(), monitor, nullptr);
  if (!win) throw ProcessingError("viewer: no OpenGL 3.3 core window (no display? try xvfb-run)");
  glfwMakeContextCurrent(win);
  glfwSwapInterval(0);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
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
    const double speed = 0.02 * std::max(scene.painting.cols, scene.painting.rows) *
                         so.units_per_pixel;  // scene units a second, per key
    CameraController cam(base, speed);
    InputEdges edges;  // every key's and button's presses
    double last_x = 0, last_y = 0;
    glfwGetCursorPos(win, &last_x, &last_y);
    const auto start = std::chrono::steady_clock::now();
    auto previous = start;
    double fps_shown = 0;
    int fps_frames = 0;
    auto fps_since = start;
    bool full = monitor != nullptr;
    // The scribble tool.
    bool scribbling = false;
    Polyline scribble;
    std::string note;
    constexpr int kLeftButton = GLFW_KEY_LAST + 1;  // InputEdges id of the left mouse button
    std::future<std::vector<StrokeMesh>> ahead;     // the next frame's meshes
    double ahead_frame = 0;
    while (!glfwWindowShouldClose(win)) {
      glfwPollEvents();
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
        return glfwGetKey(win, key) == GLFW_PRESS ||
               std::find(keys_now.begin(), keys_now.end(), key) != keys_now.end();
      };
      auto pressed = [&](int key) { return edges.pressed(key, down(key)); };
      int ww = 0, wh = 0, fbw = 0, fbh = 0;
      glfwGetWindowSize(win, &ww, &wh);
      glfwGetFramebufferSize(win, &fbw, &fbh);
      // Camera controls.
      double mx = 0, my = 0;
      glfwGetCursorPos(win, &mx, &my);
      const double ddx = mx - last_x, ddy = my - last_y;
      last_x = mx, last_y = my;
      const bool left = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      const bool left_pressed = edges.pressed(kLeftButton, left);
      if (!io.WantCaptureMouse) {
        if (scribbling) {
          if (left_pressed) clicks.push_back({mx, my});
        } else if (left) {
          cam.look(ddx, ddy);
        } else if (glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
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
          glfwSetWindowShouldClose(win, GLFW_TRUE);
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
        if (pressed(GLFW_KEY_F11)) {
          full = !full;
          GLFWmonitor* m = glfwGetPrimaryMonitor();
          const GLFWvidmode* mode = m ? glfwGetVideoMode(m) : nullptr;
          if (full && mode)
            glfwSetWindowMonitor(win, m, 0, 0, mode->width, mode->height, mode->refreshRate);
          else
            glfwSetWindowMonitor(win, nullptr, 40, 40, o.width, o.height, 0);
        }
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
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fw, fh);
      const std::vector<ObjectPose> poses =
          water && water->poses ? water->poses(frame) : std::vector<ObjectPose>{};
      renderer->draw(cam.camera(), fw, fh, water_tex ? water_tex->texture() : 0, poses);
      // HUD.
      ++fps_frames;
      const double since = std::chrono::duration<double>(now - fps_since).count();
      if (since >= 0.5) fps_shown = fps_frames / since, fps_frames = 0, fps_since = now;
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      if (!o.kiosk) {
        ImGui::SetNextWindowPos(ImVec2(8, 8));
        ImGui::Begin("inkflow", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                         ImGuiWindowFlags_NoBackground);
        ImGui::Text("%.0f fps  frame %.0f  fov %.0f", fps_shown, frame, cam.fov());
        ImGui::Text("WASD/QE move, drag look, right-drag orbit, R reset, P shot%s",
                    o.on_scribble ? ", O scribble an object" : "");
        if (scribbling) ImGui::Text("scribble: %d points", static_cast<int>(scribble.size()));
        if (!note.empty()) ImGui::TextUnformatted(note.c_str());
        ImGui::End();
        // The scribble over the view: its points and the closed line through them.
        if (scribbling && !scribble.empty()) {
          ImDrawList* dl = ImGui::GetForegroundDrawList();
          std::vector<ImVec2> pts;
          const double sx = static_cast<double>(ww) / std::max(1, fw),
                       sy = static_cast<double>(wh) / std::max(1, fh);
          for (const Vec2& p : scribble)
            if (const auto q = painting_to_screen(cam.camera(), fw, fh, p, 0.0, so.units_per_pixel))
              pts.emplace_back(static_cast<float>(q->x * sx), static_cast<float>(q->y * sy));
          if (pts.size() >= 2)
            dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(220, 40, 40, 255),
                            pts.size() >= 3 ? ImDrawFlags_Closed : ImDrawFlags_None, 2.0f);
          for (const ImVec2& q : pts) dl->AddCircleFilled(q, 4.0f, IM_COL32(220, 40, 40, 255));
        }
      }
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (pressed(GLFW_KEY_P) && !o.screenshot.empty())
        write_image(o.screenshot, read_window(fw, fh));
      ++stats.frames;
      if (o.max_frames > 0 && stats.frames >= o.max_frames) {
        if (!o.screenshot.empty()) write_image(o.screenshot, read_window(fw, fh));
        glfwSetWindowShouldClose(win, GLFW_TRUE);
      }
      glfwSwapBuffers(win);
    }
    if (ahead.valid()) ahead.wait();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  return stats;
}

}  // namespace inkflow
