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
unsigned int compile_gl_program(const std::string& vertex_source,
                                const std::string& fragment_source, const std::string& name);

/// Uploads an image (CV_8UC1 grey, CV_8UC3 BGR or CV_8UC4 BGRA, top row
/// first) as an RGBA8 texture, clamped at the edges, linear or nearest
/// filtering; returns the GL texture name. Needs a current GL context.
unsigned int upload_gl_texture(const cv::Mat& image, bool linear);

}  // namespace inkflow
