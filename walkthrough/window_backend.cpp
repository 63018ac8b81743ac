#include "walkthrough/window_backend.h"
#include "walkthrough/gl_utils.h"

#include <backends/imgui_impl_glfw.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/headless_gl.h"

namespace inkflow {

cv::Mat read_window(int w, int h) {
  cv::Mat rgba(h, w, CV_8UC4), bgr;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::flip(rgba, rgba, 0);
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

namespace {

class GlfwBackend final : public WindowBackend {
 public:
  explicit GlfwBackend(const WindowSpec& o) : o_(o) {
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
    keep_gl_driver_loaded();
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
  WindowSpec o_;
  GLFWwindow* win_ = nullptr;
  bool full_ = false;
};

/// No display: Mesa's EGL surfaceless context (as `inkflow shot` uses), a
/// width x height framebuffer, no physical input (the script plays it in).
class HeadlessBackend final : public WindowBackend {
 public:
  HeadlessBackend(int width, int height) : gl_(width, height) { gl_.bind(); }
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

}  // namespace

std::unique_ptr<WindowBackend> make_glfw_window(const WindowSpec& spec) {
  return std::make_unique<GlfwBackend>(spec);
}

std::unique_ptr<WindowBackend> make_headless_window(int width, int height) {
  return std::make_unique<HeadlessBackend>(width, height);
}

}  // namespace inkflow
