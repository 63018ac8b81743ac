// An offscreen OpenGL 3.3 core context without a display server: Mesa's EGL
// surfaceless platform and a framebuffer object. The walk-through renderer
// uses it for `inkflow shot` and for tests.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace inkflow {

/// Owns an EGL display + context and a W x H RGBA8 colour / depth framebuffer,
/// current on the creating thread.
class HeadlessGlContext {
 public:
  /// Creates the context. Throws ProcessingError with the EGL/GL reason when
  /// no OpenGL 3.3 core context can be made (e.g. no Mesa EGL installed).
  HeadlessGlContext(int width, int height);
  ~HeadlessGlContext();
  HeadlessGlContext(const HeadlessGlContext&) = delete;
  HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe ... / 4.5 (Core Profile) Mesa".
  std::string renderer() const;
  /// Binds the offscreen framebuffer as the draw target.
  void bind() const;
  /// Reads the framebuffer as a CV_8UC3 BGR image, top row first.
  cv::Mat read_pixels() const;
  /// Reads the part box of the framebuffer (pixels, origin top-left, y down;
  /// CHECKed to lie inside it) as a CV_8UC3 BGR image of box's size, top row
  /// first: the same pixels as read_pixels()(box).
  cv::Mat read_pixels(const cv::Rect& box) const;
  /// Waits until the GL has finished drawing (glFinish).
  void finish() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace inkflow
