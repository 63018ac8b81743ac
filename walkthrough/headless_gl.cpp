#include "walkthrough/headless_gl.h"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/gl_utils.h"

namespace inkflow {

struct HeadlessGlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint fbo = 0, colour = 0, depth = 0;
};

namespace {
std::string egl_error(const char* what) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " (EGL error 0x%04x)", eglGetError());
  return std::string("headless OpenGL: ") + what + buf;
}
}  // namespace

HeadlessGlContext::HeadlessGlContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  INKFLOW_CHECK_GT(width, 0);
  INKFLOW_CHECK_GT(height, 0);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display)
    impl_->display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (impl_->display == EGL_NO_DISPLAY)
    throw ProcessingError(egl_error("no surfaceless EGL display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(impl_->display, &major, &minor))
    throw ProcessingError(egl_error("eglInitialize failed"));
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(impl_->display, config_attribs, &config, 1, &n) || n < 1) {
    // Surfaceless displays may expose configs without a surface type.
    const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (!eglChooseConfig(impl_->display, any, &config, 1, &n) || n < 1)
      throw ProcessingError(egl_error("no EGL config with OpenGL"));
  }
  if (!eglBindAPI(EGL_OPENGL_API)) throw ProcessingError(egl_error("eglBindAPI(OpenGL) failed"));
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                3,
                                EGL_CONTEXT_MINOR_VERSION,
                                3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_NONE};
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, ctx_attribs);
  if (impl_->context == EGL_NO_CONTEXT)
    throw ProcessingError(egl_error("cannot create an OpenGL 3.3 core context"));
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
    throw ProcessingError(egl_error("eglMakeCurrent failed"));
  keep_gl_driver_loaded();
  glGenFramebuffers(1, &impl_->fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
  glGenRenderbuffers(1, &impl_->colour);
  glBindRenderbuffer(GL_RENDERBUFFER, impl_->colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl_->colour);
  glGenRenderbuffers(1, &impl_->depth);
  glBindRenderbuffer(GL_RENDERBUFFER, impl_->depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, impl_->depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw ProcessingError("headless OpenGL: offscreen framebuffer is incomplete");
  glViewport(0, 0, width, height);
}

HeadlessGlContext::~HeadlessGlContext() {
  if (impl_->context != EGL_NO_CONTEXT) {
    glDeleteFramebuffers(1, &impl_->fbo);
    glDeleteRenderbuffers(1, &impl_->colour);
    glDeleteRenderbuffers(1, &impl_->depth);
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
  }
  if (impl_->display != EGL_NO_DISPLAY) eglTerminate(impl_->display);
}

std::string HeadlessGlContext::renderer() const {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

void HeadlessGlContext::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
  glViewport(0, 0, width_, height_);
}

void HeadlessGlContext::finish() const {
  glFinish();
}

cv::Mat HeadlessGlContext::read_pixels() const {
  return read_pixels({0, 0, width_, height_});
}

cv::Mat HeadlessGlContext::read_pixels(const cv::Rect& box) const {
  INKFLOW_CHECK(box.width > 0 && box.height > 0 && (box & cv::Rect(0, 0, width_, height_)) == box);
  cv::Mat rgba(box.height, box.width, CV_8UC4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's rows count from the bottom.
  glReadPixels(box.x, height_ - box.y - box.height, box.width, box.height, GL_RGBA,
               GL_UNSIGNED_BYTE, rgba.data);
  cv::Mat flipped, bgr;
  cv::flip(rgba, flipped, 0);  // GL's first row is the bottom one
  cv::cvtColor(flipped, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

}  // namespace inkflow
