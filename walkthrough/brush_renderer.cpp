#include "walkthrough/brush_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/gl_utils.h"
#include "walkthrough/shaders.h"

namespace inkflow {

struct BrushRenderer::Impl {
  GLuint program = 0, vao = 0, vbo = 0, brushes = 0, behind = 0, behind_fbo = 0;
  GLint u_view = -1, u_mode = -1, u_brushes = -1;
  int layers = 1;
  cv::Size behind_size;
  const void* behind_data = nullptr;
  std::vector<float> data;
  std::size_t vertices = 0;
};

namespace {

constexpr int kFloats = 9;  // position 2, uv 2, colour 3, alpha 1, layer 1

/// Spine points at most `spacing` apart are merged: a strip of few quads.
void thinned(const Polyline& spine, double spacing, Polyline& out) {
  out.clear();
  if (spine.size() <= 2) {
    out = spine;
    return;
  }
  out.push_back(spine.front());
  double run = 0;
  for (std::size_t k = 1; k + 1 < spine.size(); ++k) {
    run += distance(spine[k], spine[k - 1]);
    if (run >= spacing) out.push_back(spine[k]), run = 0;
  }
  out.push_back(spine.back());
}

}  // namespace

BrushRenderer::BrushRenderer(const std::vector<cv::Mat>& brushes) : impl_(new Impl) {
  INKFLOW_CHECK(!brushes.empty());
  const cv::Size size = brushes[0].size();
  for (const auto& b : brushes) INKFLOW_CHECK(b.type() == CV_8UC1 && b.size() == size);
  Impl& m = *impl_;
  m.program = compile_gl_program(shaders::kBrushVert, shaders::kBrushFrag, "brush");
  m.u_view = glGetUniformLocation(m.program, "view");
  m.u_mode = glGetUniformLocation(m.program, "mode");
  m.u_brushes = glGetUniformLocation(m.program, "brushes");
  m.layers = static_cast<int>(brushes.size());
  glGenTextures(1, &m.brushes);
  glBindTexture(GL_TEXTURE_2D_ARRAY, m.brushes);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, size.width, size.height, m.layers, 0, GL_RED,
               GL_UNSIGNED_BYTE, nullptr);
  for (int k = 0; k < m.layers; ++k) {
    const cv::Mat b = brushes[k].isContinuous() ? brushes[k] : brushes[k].clone();
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, k, size.width, size.height, 1, GL_RED,
                    GL_UNSIGNED_BYTE, b.data);
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  const GLsizei stride = kFloats * sizeof(float);
  const int sizes[5] = {2, 2, 3, 1, 1};
  std::size_t offset = 0;
  for (int a = 0; a < 5; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset * sizeof(float)));
    offset += sizes[a];
  }
  glBindVertexArray(0);
}

BrushRenderer::~BrushRenderer() {
  Impl& m = *impl_;
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  glDeleteTextures(1, &m.brushes);
  if (m.behind) glDeleteTextures(1, &m.behind);
  if (m.behind_fbo) glDeleteFramebuffers(1, &m.behind_fbo);
  glDeleteProgram(m.program);
}

std::size_t BrushRenderer::last_vertices() const {
  return impl_->vertices;
}

void BrushRenderer::draw(const std::vector<BrushStroke>& strokes, const Rect& view,
                         const cv::Scalar& canvas, const cv::Mat& behind, bool coverage) {
  Impl& m = *impl_;
  // The canvas, or the source behind the strokes (a copy scaled to the viewport).
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  if (coverage)
    glClearColor(0, 0, 0, 1);
  else
    glClearColor(static_cast<float>(canvas[2] / 255), static_cast<float>(canvas[1] / 255),
                 static_cast<float>(canvas[0] / 255), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!behind.empty() && !coverage) {
    // The source behind: a framebuffer reading it (bottom row first), blitted
    // from the view rectangle onto the viewport.
    INKFLOW_CHECK(behind.type() == CV_8UC3);
    if (m.behind_data != behind.data || m.behind_size != behind.size()) {
      if (m.behind) glDeleteTextures(1, &m.behind);
      if (m.behind_fbo) glDeleteFramebuffers(1, &m.behind_fbo);
      cv::Mat flipped;
      cv::flip(behind, flipped, 0);
      m.behind = upload_gl_texture(flipped, true);
      glGenFramebuffers(1, &m.behind_fbo);
      m.behind_data = behind.data;
      m.behind_size = behind.size();
    }
    GLint draw_fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.behind_fbo);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.behind, 0);
    const int H = behind.rows;
    glBlitFramebuffer(view.x, H - view.y - view.height, view.x + view.width, H - view.y, vp[0],
                      vp[1], vp[0] + vp[2], vp[1] + vp[3], GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw_fbo));
  }
  // The strokes: two triangles per quad of their strips.
  std::vector<float>& d = m.data;
  d.clear();
  auto push = [&](const Vec2& p, float u, float v, const BrushStroke& s, float layer) {
    d.insert(d.end(), {static_cast<float>(p.x), static_cast<float>(p.y), u, v, s.colour[2],
                       s.colour[1], s.colour[0], static_cast<float>(s.alpha), layer});
  };
  d.reserve(strokes.size() * 8 * 6 * kFloats);
  Polyline spine;
  std::vector<Vec2> st;
  std::vector<float> u;
  for (const BrushStroke& s : strokes) {
    thinned(s.spine, std::max(3.0, 1.5 * s.width), spine);
    stroke_strip(spine, s.width, s.centre, st);
    const std::size_t n = st.size() / 2;
    if (n < 2) continue;
    u.assign(n, 0.f);
    double total = 0;
    for (std::size_t k = 1; k < n; ++k)
      total += distance(0.5 * (st[2 * k] + st[2 * k + 1]), 0.5 * (st[2 * k - 2] + st[2 * k - 1])),
          u[k] = static_cast<float>(total);
    for (auto& x : u) x = total > 0 ? static_cast<float>(x / total) : 0.f;
    const float layer = static_cast<float>(((s.brush % m.layers) + m.layers) % m.layers);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const Vec2 &l0 = st[2 * k], &r0 = st[2 * k + 1], &l1 = st[2 * k + 2], &r1 = st[2 * k + 3];
      push(l0, u[k], 0, s, layer), push(r0, u[k], 1, s, layer), push(l1, u[k + 1], 0, s, layer);
      push(r0, u[k], 1, s, layer), push(r1, u[k + 1], 1, s, layer), push(l1, u[k + 1], 0, s, layer);
    }
  }
  m.vertices = d.size() / kFloats;
  glUseProgram(m.program);
  glUniform4f(m.u_view, static_cast<float>(view.x), static_cast<float>(view.y),
              static_cast<float>(view.width), static_cast<float>(view.height));
  glUniform1i(m.u_mode, coverage ? 1 : 0);
  glUniform1i(m.u_brushes, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, m.brushes);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, d.size() * sizeof(float), d.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.vertices));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace inkflow
