#include "walkthrough/screen_picking.h"

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace inkflow {

namespace {

glm::dmat4 view_projection(const SceneCamera& c, int width, int height) {
  const glm::dvec3 eye(c.position[0], c.position[1], c.position[2]);
  const glm::dvec3 at(c.target[0], c.target[1], c.target[2]);
  return glm::perspective(glm::radians(c.fov_deg), static_cast<double>(width) / std::max(1, height),
                          c.znear, c.zfar) *
         glm::lookAt(eye, at, glm::dvec3(0, 1, 0));
}

}  // namespace

std::optional<Vec2> screen_to_painting(const SceneCamera& camera, int width, int height,
                                       const Vec2& screen, double depth, double units) {
  const glm::dmat4 inv = glm::inverse(view_projection(camera, width, height));
  const double nx = 2.0 * screen.x / width - 1.0, ny = 1.0 - 2.0 * screen.y / height;
  glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
  a /= a.w, b /= b.w;
  const glm::dvec3 dir = glm::dvec3(b) - glm::dvec3(a);
  const double z = depth * units;
  if (std::abs(dir.z) < 1e-12) return std::nullopt;
  const double t = (z - a.z) / dir.z;
  if (t < 0) return std::nullopt;
  const glm::dvec3 p = glm::dvec3(a) + t * dir;
  return Vec2{p.x / units, -p.y / units};
}

std::optional<Vec2> painting_to_screen(const SceneCamera& camera, int width, int height,
                                       const Vec2& painting, double depth, double units) {
  const glm::dvec4 clip = view_projection(camera, width, height) *
                          glm::dvec4(painting.x * units, -painting.y * units, depth * units, 1.0);
  if (clip.w <= 0) return std::nullopt;
  return Vec2{(clip.x / clip.w + 1.0) * 0.5 * width, (1.0 - clip.y / clip.w) * 0.5 * height};
}

}  // namespace inkflow
