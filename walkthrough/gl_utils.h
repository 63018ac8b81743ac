// OpenGL helpers the walkthrough's renderers share (shader programs,
// textures). Every function needs a current OpenGL 3.3 core context
// (HeadlessGlContext or a window).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace inkflow {

/// Compiles and links a GLSL program; throws ProcessingError carrying the
/// info log when a shader does not compile or the program does not link.
/// name names the program in the message. Needs a current GL 3.3 context.
/// Sanitizer builds only (a no-op otherwise): marks the GL driver's shared
/// libraries (Mesa's EGL, DRI/gallium, LLVM, glapi) as never unloaded, so
/// LeakSanitizer can name them in its report and tests/sanitizer/lsan.supp
/// suppresses their own leaks by name, not every unnamed frame. Call after
/// the context is current (the driver is loaded then).
void keep_gl_driver_loaded();

unsigned int compile_gl_program(const std::string& vertex_source,
                                const std::string& fragment_source, const std::string& name);

/// Uploads an image (CV_8UC1 grey, CV_8UC3 BGR or CV_8UC4 BGRA, top row
/// first) as an RGBA8 texture, clamped at the edges, linear or nearest
/// filtering; returns the GL texture name. Needs a current GL context.
unsigned int upload_gl_texture(const cv::Mat& image, bool linear);

}  // namespace inkflow
