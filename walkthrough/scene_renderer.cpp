#include "walkthrough/scene_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/gl_utils.h"
#include "walkthrough/scene_gltf.h"
#include "walkthrough/shaders.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow {

SceneCamera camera_from(const GltfCamera& c) {
  SceneCamera s;
  s.position = c.position;
  s.target = c.target;
  s.fov_deg = c.yfov_deg;
  s.znear = c.znear;
  s.zfar = c.zfar;
  return s;
}

cv::Size water_texture_size(const Scene& scene, int width, int height) {
  (void)width;
  // default_camera fits the painting's height, with a 5% margin, into the view.
  const double pw = scene.painting.cols, ph = scene.painting.rows;
  const double s = std::min(1.0, height / (1.05 * ph));
  return {std::max(16, static_cast<int>(std::lround(pw * s))),
          std::max(16, static_cast<int>(std::lround(ph * s)))};
}

WaterTexture::WaterTexture(int width, int height) : width_(width), height_(height) {
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw ProcessingError("water texture: framebuffer incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

WaterTexture::~WaterTexture() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void WaterTexture::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

struct SceneRenderer::Impl {
  struct Layer {
    GLuint vao = 0, vbo = 0, ibo = 0, texture = 0;
    GLsizei indices = 0;
    bool water = false;
    bool opaque = false;      ///< no cut-out needed: drawn by the opaque program
    bool full_water = false;  ///< flow-plane tiles wholly inside the water
    double depth = 0;
  };
  GLuint program = 0, mask = 0, opaque = 0, full_water = 0;
  GLint o_vp = -1, o_image = -1, o_offset = -1, w_vp = -1, w_image = -1, w_offset = -1;
  GLint u_vp = -1, u_image = -1, u_mask = -1, u_use_mask = -1, u_offset = -1, u_opacity = -1,
        u_blend = -1;
  double units = 0.01;
  std::vector<Layer> layers;  ///< the still layers, nearest first
  std::vector<Layer> moving;  ///< the moving objects in the scene's order
};

SceneRenderer::SceneRenderer(const Scene& scene, const SceneOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.program = compile_gl_program(shaders::kSceneVert, shaders::kSceneFrag, "scene shader");
  m.opaque = compile_gl_program(shaders::kSceneVert, shaders::kSceneOpaqueFrag, "opaque shader");
  m.o_vp = glGetUniformLocation(m.opaque, "view_projection");
  m.o_image = glGetUniformLocation(m.opaque, "image");
  m.o_offset = glGetUniformLocation(m.opaque, "offset");
  m.full_water = compile_gl_program(shaders::kSceneVert, shaders::kSceneWaterFrag, "water shader");
  m.w_vp = glGetUniformLocation(m.full_water, "view_projection");
  m.w_image = glGetUniformLocation(m.full_water, "image");
  m.w_offset = glGetUniformLocation(m.full_water, "offset");
  m.u_vp = glGetUniformLocation(m.program, "view_projection");
  m.u_image = glGetUniformLocation(m.program, "image");
  m.u_mask = glGetUniformLocation(m.program, "mask");
  m.u_use_mask = glGetUniformLocation(m.program, "use_mask");
  m.u_offset = glGetUniformLocation(m.program, "offset");
  m.u_opacity = glGetUniformLocation(m.program, "opacity");
  m.u_blend = glGetUniformLocation(m.program, "blend");
  m.units = options.units_per_pixel;
  if (!scene.water.empty()) m.mask = upload_gl_texture(scene.water, true);
  auto upload = [&](const std::vector<float>& v, const std::vector<GLuint>& idx, Impl::Layer& g) {
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, idx.size() * sizeof(GLuint), idx.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glBindVertexArray(0);
    g.indices = static_cast<GLsizei>(idx.size());
  };
  for (const GltfLayer& l : scene_layers(scene, options)) {
    Impl::Layer g;
    const std::string kind = l.extras.value("kind", std::string());
    const bool moving = l.extras.value("moving", false);
    g.water = kind == "flow plane";
    // The background has no alpha; a still object's mesh covers its cut-out
    // exactly, so neither needs the cut-out's discard.
    g.opaque = (!l.blend && l.texture.channels() == 3) || (kind == "object" && !moving);
    g.depth = l.extras.value("depth", 0.0);
    g.texture = upload_gl_texture(l.texture, true);
    if (g.water) {
      // The flow plane in 16 px tiles: those wholly in the water need no
      // cut-out, those on its edge do, those outside are left out.
      const cv::Mat& wm = scene.water;
      const double u = options.units_per_pixel, W = wm.cols, H = wm.rows;
      const float z = static_cast<float>(g.depth * u);
      std::vector<float> vf, ve;
      std::vector<GLuint> idf, ide;
      const cv::Rect box = cv::boundingRect(wm);
      constexpr int kTile = 16;
      for (int y = box.y; y < box.y + box.height; y += kTile)
        for (int x = box.x; x < box.x + box.width; x += kTile) {
          const cv::Rect t = cv::Rect(x, y, kTile, kTile) & box;
          const int in = cv::countNonZero(wm(t));
          if (in == 0) continue;
          const bool full = in == t.area();
          std::vector<float>& v = full ? vf : ve;
          std::vector<GLuint>& id = full ? idf : ide;
          const auto base = static_cast<GLuint>(v.size() / 5);
          const double xs[2] = {static_cast<double>(t.x), static_cast<double>(t.x + t.width)};
          const double ys[2] = {static_cast<double>(t.y), static_cast<double>(t.y + t.height)};
          for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
              v.insert(v.end(), {static_cast<float>(xs[i] * u), static_cast<float>(-ys[j] * u), z,
                                 static_cast<float>(xs[i] / W), static_cast<float>(ys[j] / H)});
          // Counter-clockwise seen from +z: (0,0) (0,1) (1,1) and (0,0) (1,1) (1,0) in (i, j).
          id.insert(id.end(), {base, base + 2, base + 3, base, base + 3, base + 1});
        }
      if (!idf.empty()) {
        Impl::Layer f = g;
        f.full_water = true;
        upload(vf, idf, f);
        m.layers.push_back(f);
      }
      if (!ide.empty()) {
        upload(ve, ide, g);
        m.layers.push_back(g);
      } else if (idf.empty()) {
        glDeleteTextures(1, &g.texture);
      } else {
        g.texture = 0;  // shared with the full tiles' layer
      }
      continue;
    }
    std::vector<float> v;
    for (std::size_t k = 0; k < l.positions.size(); ++k) {
      for (int c = 0; c < 3; ++c) v.push_back(static_cast<float>(l.positions[k][c]));
      v.push_back(static_cast<float>(l.uv[k].x));
      v.push_back(static_cast<float>(l.uv[k].y));
    }
    std::vector<GLuint> idx;
    for (const auto& t : l.triangles)
      for (int k : t) idx.push_back(static_cast<GLuint>(k));
    upload(v, idx, g);
    (moving ? m.moving : m.layers).push_back(g);
  }
  // Near to far: every layer's alpha is a cut-out (0 or 1), so layers are
  // drawn opaque (the transparent part of the flow plane's edge tiles
  // discarded; the background, still objects and the water's inner tiles by
  // shaders without discard), nearest first, and the depth test rejects what
  // they hide before it is shaded (overdraw is the
  // budget on CPU GL).
  // At equal depth the later layer (objects after the flow plane after the
  // background) lies on top, so it goes first.
  std::reverse(m.layers.begin(), m.layers.end());
  std::stable_sort(m.layers.begin(), m.layers.end(),
                   [](const Impl::Layer& a, const Impl::Layer& b) { return a.depth > b.depth; });
}

SceneRenderer::~SceneRenderer() {
  auto all = impl_->layers;
  all.insert(all.end(), impl_->moving.begin(), impl_->moving.end());
  for (auto& g : all) {
    glDeleteVertexArrays(1, &g.vao);
    glDeleteBuffers(1, &g.vbo);
    glDeleteBuffers(1, &g.ibo);
    glDeleteTextures(1, &g.texture);
  }
  if (impl_->mask) glDeleteTextures(1, &impl_->mask);
  glDeleteProgram(impl_->program);
  glDeleteProgram(impl_->opaque);
  glDeleteProgram(impl_->full_water);
}

void SceneRenderer::draw(const SceneCamera& c, int width, int height, unsigned int water,
                         const std::vector<ObjectPose>& poses) const {
  const Impl& m = *impl_;
  const glm::vec3 eye(c.position[0], c.position[1], c.position[2]);
  const glm::vec3 at(c.target[0], c.target[1], c.target[2]);
  const glm::mat4 vp = glm::perspective(glm::radians(static_cast<float>(c.fov_deg)),
                                        static_cast<float>(width) / std::max(1, height),
                                        static_cast<float>(c.znear), static_cast<float>(c.zfar)) *
                       glm::lookAt(eye, at, glm::vec3(0, 1, 0));
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glUseProgram(m.program);
  glUniformMatrix4fv(m.u_vp, 1, GL_FALSE, glm::value_ptr(vp));
  glUniform1i(m.u_image, 0);
  glUniform1i(m.u_mask, 1);
  glUniform3f(m.u_offset, 0.f, 0.f, 0.f);
  glUniform1f(m.u_opacity, 1.f);
  glUniform1i(m.u_blend, 0);
  glUseProgram(m.opaque);
  glUniformMatrix4fv(m.o_vp, 1, GL_FALSE, glm::value_ptr(vp));
  glUniform1i(m.o_image, 0);
  glUniform3f(m.o_offset, 0.f, 0.f, 0.f);
  glUseProgram(m.full_water);
  glUniformMatrix4fv(m.w_vp, 1, GL_FALSE, glm::value_ptr(vp));
  glUniform1i(m.w_image, 0);
  glUniform3f(m.w_offset, 0.f, 0.f, 0.f);
  for (const auto& g : m.layers) {
    const bool animated = g.water && water != 0 && m.mask != 0;
    glUseProgram(g.full_water && animated ? m.full_water : g.opaque ? m.opaque : m.program);
    glUniform1i(m.u_use_mask, animated ? 1 : 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, m.mask);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, animated ? water : g.texture);
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.indices, GL_UNSIGNED_INT, nullptr);
  }
  // The moving objects over what is drawn, blended (they fade in and out),
  // hidden by nearer layers through the depth test.
  glUseProgram(m.program);
  if (!m.moving.empty()) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1i(m.u_use_mask, 0);
    glUniform1i(m.u_blend, 1);
    glActiveTexture(GL_TEXTURE0);
    for (std::size_t k = 0; k < m.moving.size(); ++k) {
      const ObjectPose pose = k < poses.size() ? poses[k] : ObjectPose{};
      if (pose.opacity <= 0) continue;
      glUniform3f(m.u_offset, static_cast<float>(pose.offset.x * m.units),
                  static_cast<float>(-pose.offset.y * m.units), 0.f);
      glUniform1f(m.u_opacity, static_cast<float>(std::min(1.0, pose.opacity)));
      glBindTexture(GL_TEXTURE_2D, m.moving[k].texture);
      glBindVertexArray(m.moving[k].vao);
      glDrawElements(GL_TRIANGLES, m.moving[k].indices, GL_UNSIGNED_INT, nullptr);
    }
    glDepthMask(GL_TRUE);
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace inkflow
