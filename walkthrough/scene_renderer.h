// The 2.5D scene drawn in 3D (issue 5): the background, the flow plane with
// the animated water, the objects at their depths, seen from a perspective
// camera; shared by `inkflow shot` (headless) and the viewer.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "walkthrough/gltf_export.h"
#include "walkthrough/scene_builder.h"

namespace inkflow {

struct SceneCamera {
  Vec3 position{0, 0, 10};  ///< scene units (glTF axes: x right, y up, z towards the viewer)
  Vec3 target{0, 0, 0};
  double fov_deg = 45;  ///< vertical field of view
  double znear = 0.01, zfar = 1000;
};

SceneCamera camera_from(const GltfCamera& camera);

/// A painting-sized offscreen framebuffer with a texture: the animated water
/// is drawn into it (StrokeRenderer) and the flow plane samples it.
class WaterTexture {
 public:
  WaterTexture(int width, int height);  ///< needs a current GL 3.3 context
  ~WaterTexture();
  WaterTexture(const WaterTexture&) = delete;
  WaterTexture& operator=(const WaterTexture&) = delete;
  /// Binds its framebuffer (and a painting-sized viewport) for drawing.
  void bind() const;
  unsigned int texture() const { return texture_; }

 private:
  unsigned int fbo_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
};

/// The water texture's size for a width x height view: one texel per screen
/// pixel where the default camera shows the painting (it fits the painting's
/// height), never above the painting's own size.
cv::Size water_texture_size(const Scene& scene, int width, int height);

/// Where a moving object is drawn: its translation from its painted place
/// (painting pixels) and its opacity in [0, 1].
struct ObjectPose {
  Vec2 offset;
  double opacity = 1;
};

class SceneRenderer {
 public:
  /// Uploads the scene's layers (needs a current GL 3.3 context).
  SceneRenderer(const Scene& scene, const SceneOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws into the bound framebuffer, whose viewport is width x height:
  /// the background, the flow plane (textured by water, a WaterTexture's
  /// texture, or by the still painting when 0) and the objects; then the
  /// moving objects, blended, at moving[k] (one per moving object in the
  /// scene's order; missing ones at their painted places).
  void draw(const SceneCamera& camera, int width, int height, unsigned int water = 0,
            const std::vector<ObjectPose>& moving = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkflow
