// Where the walk-through viewer and the flow editor draw and what input they
// read (internal to walkthrough/): a GLFW window (OpenGL 3.3 core), or
// headless, an offscreen EGL context whose input comes only from a script.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#define GLFW_INCLUDE_GLCOREARB
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/geometry.h"

namespace inkflow {

/// The window a GLFW backend opens.
struct WindowSpec {
  int width = 1280, height = 720;
  bool kiosk = false;  ///< full screen on the primary monitor
  std::string title = "inkflow";
};

/// The current framebuffer's w x h pixels as CV_8UC3 BGR, top row first.
cv::Mat read_window(int w, int h);

/// Where the viewer draws and what input it reads: a GLFW window, or
/// headless (an offscreen EGL context, input only from the script).
class WindowBackend {
 public:
  virtual ~WindowBackend() = default;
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

/// A GLFW window (throws ProcessingError when none can be made: no display).
std::unique_ptr<WindowBackend> make_glfw_window(const WindowSpec& spec);
/// An offscreen EGL context of width x height (no display needed).
std::unique_ptr<WindowBackend> make_headless_window(int width, int height);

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

/// A GL texture holding an RGBA copy of a BGR(A) image.
class ImageTexture {
 public:
  ImageTexture() = default;
  ~ImageTexture() {
    if (id_) glDeleteTextures(1, &id_);
  }
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;
  void upload(const cv::Mat& image) {
    cv::Mat rgba;
    if (image.channels() == 3)
      cv::cvtColor(image, rgba, cv::COLOR_BGR2RGBA);
    else
      cv::cvtColor(image, rgba, cv::COLOR_BGRA2RGBA);
    if (!id_) glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.cols, rgba.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba.data);
  }
  ImTextureID id() const { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(id_)); }
  bool empty() const { return id_ == 0; }

 private:
  GLuint id_ = 0;
};

/// A painting point as ImGui's vector.
inline ImVec2 iv(const Vec2& v) {
  return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y));
}

}  // namespace inkflow
