#include "walkthrough/gl_utils.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#endif

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {

#if defined(__SANITIZE_ADDRESS__)
namespace {
int keep_loaded(struct dl_phdr_info* info, std::size_t, void*) {
  const std::string name = info->dlpi_name ? info->dlpi_name : "";
  for (const char* driver : {"_dri.so", "libgallium", "libEGL_mesa", "libglapi", "libLLVM"})
    if (name.find(driver) != std::string::npos)
      dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // a reference kept
  return 0;
}
}  // namespace
void keep_gl_driver_loaded() {
  dl_iterate_phdr(keep_loaded, nullptr);
}
#else
void keep_gl_driver_loaded() {}
#endif

namespace {

GLuint compile(GLenum type, const std::string& src, const std::string& name) {
  const GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    glDeleteShader(s);
    throw ProcessingError(name + ": " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                          " shader does not compile: " + log);
  }
  return s;
}

}  // namespace

unsigned int upload_gl_texture(const cv::Mat& image, bool linear) {
  cv::Mat rgba;
  if (image.channels() == 4)
    cv::cvtColor(image, rgba, cv::COLOR_BGRA2RGBA);
  else if (image.channels() == 3)
    cv::cvtColor(image, rgba, cv::COLOR_BGR2RGBA);
  else
    cv::cvtColor(image, rgba, cv::COLOR_GRAY2RGBA);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.cols, rgba.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

unsigned int compile_gl_program(const std::string& vs, const std::string& fs,
                                const std::string& name) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, name);
  GLuint f = 0;
  try {
    f = compile(GL_FRAGMENT_SHADER, fs, name);
  } catch (...) {
    glDeleteShader(v);
    throw;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(p, sizeof(log), nullptr, log);
    glDeleteProgram(p);
    throw ProcessingError(name + ": program does not link: " + log);
  }
  return p;
}

}  // namespace inkflow
