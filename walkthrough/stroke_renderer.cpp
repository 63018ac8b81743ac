#include "walkthrough/stroke_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/gl_utils.h"
#include "walkthrough/shaders.h"

namespace inkflow {

namespace {

constexpr float kInvisible = 0.5f / 255.f;

}  // namespace

struct StrokeRenderer::Impl {
  GLuint program = 0, vao = 0, vbo = 0, background = 0, ratio = 0;
  GLuint keep_out = 0;  ///< the keep-out mask (GL_R8UI, painting pixels), 0 = none
  GLuint blit_texture = 0, blit_fbo = 0;      ///< the background bottom row first, for 1:1 copies
  GLuint scaled_texture = 0, scaled_fbo = 0;  ///< the same resized to scaled_w x scaled_h
  int scaled_w = 0, scaled_h = 0;
  cv::Mat background_bgr;
  int width = 0, height = 0;
  GLint u_view = -1, u_mode = -1, u_image = -1, u_keep_out = -1, u_has_keep_out = -1;
  /// What update_background changed and a texture does not hold yet (painting
  /// pixels): each texture is brought up to date when a draw uses it, so a
  /// frame uploads only the copy it draws from (animate draws the painting
  /// 1:1 from blit_texture or scaled from background, rarely both).
  cv::Rect stale_background, stale_blit;
  bool stale_scaled = false;
  cv::Mat upload_rgba, upload_flipped;  ///< reused between uploads

  /// The textures' stale parts uploaded from background_bgr.
  void refresh_background();
  void refresh_blit();
  /// The background resized to width x height as a copy source (scaled_fbo).
  void rebuild_scaled(int w, int h);
};

namespace {

/// A framebuffer reading an image (BGR, stored bottom row first and RGBA
/// like the framebuffers drawn into), the source of glBlitFramebuffer copies.
void copy_source(const cv::Mat& bgr, GLuint& texture, GLuint& fbo) {
  cv::Mat flipped, bgra;
  cv::flip(bgr, flipped, 0);
  cv::cvtColor(flipped, bgra, cv::COLOR_BGR2BGRA);
  texture = upload_gl_texture(bgra, false);
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

}  // namespace

void StrokeRenderer::Impl::refresh_background() {
  const cv::Rect b = stale_background;
  if (b.empty()) return;
  cv::cvtColor(background_bgr(b), upload_rgba, cv::COLOR_BGR2RGBA);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, background);
  glTexSubImage2D(GL_TEXTURE_2D, 0, b.x, b.y, b.width, b.height, GL_RGBA, GL_UNSIGNED_BYTE,
                  upload_rgba.data);
  stale_background = {};
}

void StrokeRenderer::Impl::refresh_blit() {
  const cv::Rect b = stale_blit;
  if (b.empty()) return;
  // The copy source is stored bottom row first.
  cv::cvtColor(background_bgr(b), upload_rgba, cv::COLOR_BGR2RGBA);
  cv::flip(upload_rgba, upload_flipped, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, blit_texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, b.x, height - b.y - b.height, b.width, b.height, GL_RGBA,
                  GL_UNSIGNED_BYTE, upload_flipped.data);
  stale_blit = {};
}

void StrokeRenderer::Impl::rebuild_scaled(int w, int h) {
  if (scaled_fbo) glDeleteFramebuffers(1, &scaled_fbo);
  if (scaled_texture) glDeleteTextures(1, &scaled_texture);
  cv::Mat small;
  cv::resize(background_bgr, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  copy_source(small, scaled_texture, scaled_fbo);
  scaled_w = w, scaled_h = h;
  stale_scaled = false;
}

StrokeRenderer::StrokeRenderer(const cv::Mat& painting, const cv::Mat& background,
                               const cv::Mat& keep_out, const cv::Mat& ink_share)
    : impl_(std::make_unique<Impl>()) {
  INKFLOW_CHECK(painting.type() == CV_8UC3 && background.type() == CV_8UC3);
  INKFLOW_CHECK(painting.size() == background.size());
  INKFLOW_CHECK(keep_out.empty() ||
                (keep_out.type() == CV_8UC1 && keep_out.size() == painting.size()));
  INKFLOW_CHECK(ink_share.empty() ||
                (ink_share.type() == CV_8UC1 && ink_share.size() == painting.size()));
  Impl& m = *impl_;
  m.width = painting.cols, m.height = painting.rows;
  m.program = compile_gl_program(shaders::kStrokeVert, shaders::kStrokeFrag, "stroke shader");
  m.u_view = glGetUniformLocation(m.program, "view");
  m.u_mode = glGetUniformLocation(m.program, "mode");
  m.u_image = glGetUniformLocation(m.program, "image");
  m.u_keep_out = glGetUniformLocation(m.program, "keep_out");
  m.u_has_keep_out = glGetUniformLocation(m.program, "has_keep_out");
  // The ink's darkening: painting / background, per channel, at most 1, as
  // a byte. It depends on the two bytes only: a table of all 65536 pairs,
  // made by the same float steps (a fine scan's three float copies were a
  // second of the renderer's set-up).
  cv::Mat r8(painting.size(), CV_8UC3);
  {
    cv::Mat p(1, 256 * 256, CV_32F), b(1, 256 * 256, CV_32F), r;
    for (int i = 0; i < 256 * 256; ++i) {
      p.at<float>(i) = static_cast<float>(i >> 8);
      b.at<float>(i) = static_cast<float>(i & 255);
    }
    cv::divide(p, cv::max(b, 1.0), r);
    r = cv::min(r, 1.0);
    cv::Mat table;
    r.convertTo(table, CV_8U, 255.0);
    const uchar* t = table.ptr<uchar>();
    cv::parallel_for_(cv::Range(0, painting.rows), [&](const cv::Range& rows) {
      for (int y = rows.start; y < rows.end; ++y) {
        const uchar* pp = painting.ptr<uchar>(y);
        const uchar* pb = background.ptr<uchar>(y);
        uchar* pr = r8.ptr<uchar>(y);
        for (int x = 0; x < 3 * painting.cols; ++x) pr[x] = t[(pp[x] << 8) | pb[x]];
      }
    });
  }
  // Linear filtering for the ink, which moves by fractions of a pixel; the
  // background is drawn 1:1 (nearest) unless the view is scaled.
  cv::Mat r8a;
  cv::cvtColor(r8, r8a, cv::COLOR_BGR2BGRA);  // four bytes a texel: the rasterizer's own layout
  if (!ink_share.empty()) {  // alpha: the count of strokes sharing the texel's darkening
    cv::Mat count = cv::max(ink_share, 1);
    cv::insertChannel(count, r8a, 3);
  }
  m.ratio = upload_gl_texture(r8a, true);
  m.background = upload_gl_texture(background, false);
  m.background_bgr = background.clone();
  // (The same bottom row first, for 1:1 views, is made when one is drawn.)
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  const GLsizei stride = 5 * sizeof(float);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(4 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glBindVertexArray(0);
  // The keep-out mask, one byte a texel, read by the ink pass at the
  // fragment's painting pixel (texelFetch: no filtering).
  if (!keep_out.empty() && cv::countNonZero(keep_out) > 0) {
    const cv::Mat mask = keep_out.isContinuous() ? keep_out : keep_out.clone();
    glGenTextures(1, &m.keep_out);
    glBindTexture(GL_TEXTURE_2D, m.keep_out);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, mask.cols, mask.rows, 0, GL_RED_INTEGER,
                 GL_UNSIGNED_BYTE, mask.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
}

StrokeRenderer::~StrokeRenderer() {
  Impl& m = *impl_;
  glDeleteBuffers(1, &m.vbo);
  if (m.keep_out) glDeleteTextures(1, &m.keep_out);
  glDeleteFramebuffers(1, &m.blit_fbo);
  if (m.scaled_fbo) glDeleteFramebuffers(1, &m.scaled_fbo);
  if (m.scaled_texture) glDeleteTextures(1, &m.scaled_texture);
  glDeleteTextures(1, &m.blit_texture);
  glDeleteVertexArrays(1, &m.vao);
  glDeleteTextures(1, &m.background);
  glDeleteTextures(1, &m.ratio);
  glDeleteProgram(m.program);
}

void StrokeRenderer::update_background(const cv::Mat& background, const cv::Rect& box) {
  Impl& m = *impl_;
  INKFLOW_CHECK(background.type() == CV_8UC3 && background.cols == m.width &&
                background.rows == m.height);
  const cv::Rect b = box & cv::Rect(0, 0, m.width, m.height);
  if (b.empty()) return;
  background(b).copyTo(edit_background(b)(b));
}

cv::Mat& StrokeRenderer::edit_background(const cv::Rect& box) {
  Impl& m = *impl_;
  const cv::Rect b = box & cv::Rect(0, 0, m.width, m.height);
  if (!b.empty()) {
    m.stale_background |= b;
    m.stale_blit |= b;
    if (m.scaled_fbo) m.stale_scaled = true;
  }
  return m.background_bgr;
}

void StrokeRenderer::set_copy_size(int width, int height) {
  INKFLOW_CHECK(width > 0 && height > 0);
  impl_->rebuild_scaled(width, height);
}

void StrokeRenderer::draw(const std::vector<StrokeMesh>& strokes, const Rect& view,
                          const cv::Rect& clip) const {
  // The textures are brought up to date here (a cache of background_bgr):
  // the draw is const for its callers.
  Impl& m = *impl_;
  glUseProgram(m.program);
  glUniform4f(m.u_view, static_cast<float>(view.x), static_cast<float>(view.y),
              static_cast<float>(view.width), static_cast<float>(view.height));
  glUniform1i(m.u_image, 0);
  glUniform1i(m.u_keep_out, 1);
  glUniform1i(m.u_has_keep_out, m.keep_out != 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, m.keep_out);
  GLint vp[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, vp);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  // Background: a plain copy when the view is the whole painting at 1:1 at
  // the framebuffer's origin, else one textured quad over the view.
  const bool whole = vp[0] == 0 && vp[1] == 0 && view == Rect{0, 0, m.width, m.height};
  const bool full = whole && vp[2] == m.width && vp[3] == m.height;
  const bool scaled = whole && m.scaled_fbo && vp[2] == m.scaled_w && vp[3] == m.scaled_h;
  // The clip in GL's frame (rows from the bottom of the viewport, which here
  // starts at the framebuffer's origin whenever the background is copied).
  const int gx0 = clip.x, gy0 = vp[1] + vp[3] - clip.y - clip.height;
  if (full && !m.blit_fbo) {
    // The background bottom row first and RGBA like the framebuffer, so a
    // 1:1 view is a plain copy (glBlitFramebuffer) instead of a textured quad.
    copy_source(m.background_bgr, m.blit_texture, m.blit_fbo);
    m.stale_blit = {};
  } else if (full) {
    m.refresh_blit();
  } else if (scaled && m.stale_scaled)
    m.rebuild_scaled(m.scaled_w, m.scaled_h);
  if (full || scaled) {
    GLint target = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, full ? m.blit_fbo : m.scaled_fbo);
    // The copy is limited by its own rectangle, not by a scissor: with one
    // it ran slower on llvmpipe (a 1000 x 600 frame 5.5 -> 7.8 ms).
    if (clip.empty())
      glBlitFramebuffer(0, 0, vp[2], vp[3], 0, 0, vp[2], vp[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    else
      glBlitFramebuffer(gx0, gy0, gx0 + clip.width, gy0 + clip.height, gx0, gy0, gx0 + clip.width,
                        gy0 + clip.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(target));
  }
  if (!clip.empty()) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(gx0, gy0, clip.width, clip.height);
  }
  if (!(full || scaled)) {
    m.refresh_background();
    const float x0 = static_cast<float>(view.x), y0 = static_cast<float>(view.y);
    const float x1 = x0 + view.width, y1 = y0 + view.height;
    const float W = static_cast<float>(m.width), H = static_cast<float>(m.height);
    const float q[6][5] = {{x0, y0, x0 / W, y0 / H, 1}, {x1, y0, x1 / W, y0 / H, 1},
                           {x1, y1, x1 / W, y1 / H, 1}, {x0, y0, x0 / W, y0 / H, 1},
                           {x1, y1, x1 / W, y1 / H, 1}, {x0, y1, x0 / W, y1 / H, 1}};
    glBufferData(GL_ARRAY_BUFFER, sizeof(q), q, GL_STREAM_DRAW);
    glUniform1i(m.u_mode, 0);
    glBindTexture(GL_TEXTURE_2D, m.background);
    const GLint filter = vp[2] == view.width && vp[3] == view.height ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glDrawArrays(GL_TRIANGLES, 0, 6);
  }
  // Strokes: one buffer of all triangles, multiplied into the framebuffer.
  std::vector<float> data;
  std::size_t tris = 0;
  for (const auto& s : strokes) tris += s.triangles.size();
  data.reserve(tris * 15);
  for (const auto& s : strokes) {
    for (const auto& t : s.triangles) {
      // Ink below half a grey level everywhere on the triangle: nothing to draw.
      if (s.alpha[t[0]] < kInvisible && s.alpha[t[1]] < kInvisible && s.alpha[t[2]] < kInvisible)
        continue;
      for (int k : t) {
        data.push_back(static_cast<float>(s.vertices[k].x));
        data.push_back(static_cast<float>(s.vertices[k].y));
        data.push_back(static_cast<float>(s.uv[k].x));
        data.push_back(static_cast<float>(s.uv[k].y));
        data.push_back(s.alpha[k]);
      }
    }
  }
  if (!data.empty()) {
    glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_STREAM_DRAW);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);  // ink multiplies: layers of ink compound
    glUniform1i(m.u_mode, 1);
    glBindTexture(GL_TEXTURE_2D, m.ratio);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(data.size() / 5));
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_BLEND);
  }
  if (!clip.empty()) glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

}  // namespace inkflow
