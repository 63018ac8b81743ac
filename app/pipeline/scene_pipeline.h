// The 2.5D scene of a project and its shots (issue 5), shared by `inkflow
// scene`, `inkflow shot`, the viewer and the tests.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "app/pipeline/animation_pipeline.h"
#include "core/project.h"
#include "walkthrough/gltf_export.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_renderer.h"
#include "walkthrough/viewer.h"

namespace inkflow::pipeline {

/// The project's scene: objects, background, and the water (the flow regions
/// less the still objects' outlines). Scene objects named like a moving
/// object of the project ("objects") are moving: boats on the water.
/// Throws InputError for bad input.
Scene project_scene(const Project& project, const std::string& project_path,
                    const SceneOptions& options);

/// The scene's moving objects at a frame (in the scene's order), from the
/// animation's boats (none without an animation).
std::vector<ObjectPose> moving_poses(const Scene& scene, const AnimationScene* animation,
                                     double frame);

/// The viewer's scribble tool (issue 5): points clicked round an object
/// (painting pixels) become a new scene object "object N" (Intelligent
/// Scissors outline, depth 100 px) of the project: the scene is rebuilt with
/// it, and project_path gets it (rewritten atomically) and project too. A
/// scribble that makes no object (off the painting, no area) changes nothing
/// and says why.
ScribbleResult add_scribbled_object(Project& project, const std::string& project_path,
                                    const SceneOptions& options, const Polyline& points);

/// The scene as a GLB's contents (what `inkflow scene` and `inkflow web`
/// write): its layers with the boats' trips as node animations (a key every
/// 1/30 s), the default camera, and the extras: the project relative to the
/// GLB's folder (glb_path), the painting, its size, the water depth and the
/// scene options.
struct SceneGlb {
  std::vector<GltfLayer> layers;
  GltfCamera camera;
  nlohmann::json extras;
  int moving = 0;  ///< layers that move along a path
};
SceneGlb scene_glb(const Project& project, const std::string& project_path, const Scene& scene,
                   const SceneOptions& options, const std::string& glb_path);

/// Renders many shots of one scene (tours): one headless GL context, the
/// scene's layers, the water's texture and the stroke renderer made once.
/// scene and animation (may be null: the still painting on the water) must
/// outlive it.
class ShotRenderer {
 public:
  ShotRenderer(const Scene& scene, const AnimationScene* animation, const SceneOptions& options,
               int width, int height);
  ~ShotRenderer();
  ShotRenderer(const ShotRenderer&) = delete;
  ShotRenderer& operator=(const ShotRenderer&) = delete;
  /// The scene from camera at frame `frame` of the animation, CV_8UC3 BGR
  /// width x height. Frames are cheapest in increasing order (the boats' wake).
  cv::Mat render(const SceneCamera& camera, double frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Renders the scene from camera at frame `frame` of the animation (the
/// water plane carries the animated strokes) into a width x height BGR image,
/// headless. animation may be null (the still painting on the water).
cv::Mat render_shot(const Scene& scene, const AnimationScene* animation,
                    const SceneOptions& options, const SceneCamera& camera, double frame, int width,
                    int height);

}  // namespace inkflow::pipeline
