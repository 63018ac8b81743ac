#include "app/scene_pipeline.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::app {

Scene project_scene(const Project& p, const std::string& path, const SceneOptions& options) {
  if (p.scene_objects.empty())
    throw InputError(path, "scene.objects is empty: give the objects to lift");
  const cv::Mat painting = read_image_bgr(p.resolve(p.painting));
  const FlowRegions regions{p.regions, p.polygons};
  validate_regions(regions, painting.cols, painting.rows, path + ": regions", path + ": polygons");
  cv::Mat water;
  if (!p.regions.empty() || !p.polygons.empty())
    water = region_mask(regions, painting.cols, painting.rows);
  Scene scene = build_scene(painting, p.scene_objects, water, p.water_depth, options, path);
  for (auto& ob : scene.objects)
    for (const auto& m : p.objects) ob.moving = ob.moving || m.name == ob.name;
  // The still objects stand on the water: the flow plane leaves their outlines out.
  if (!scene.water.empty())
    for (const auto& ob : scene.objects) {
      if (ob.moving) continue;
      std::vector<std::vector<cv::Point>> poly(1);
      for (const Vec2& v : ob.mesh.outline) poly[0].emplace_back(cvRound(v.x), cvRound(v.y));
      cv::fillPoly(scene.water, poly, cv::Scalar(0));
    }
  return scene;
}

std::vector<ObjectPose> moving_poses(const Scene& scene, const AnimationScene* animation,
                                     double frame) {
  std::vector<ObjectPose> out;
  const std::vector<BoatPose> boats =
      animation ? animation->boat_poses(frame) : std::vector<BoatPose>{};
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    if (!scene.objects[k].moving) continue;
    ObjectPose pose;
    for (std::size_t b = 0; b < boats.size(); ++b)
      if (animation->boats[b].scene_object == static_cast<int>(k))
        pose = {boats[b].offset, boats[b].opacity};
    out.push_back(pose);
  }
  return out;
}

cv::Mat render_shot(const Scene& scene, const AnimationScene* animation,
                    const SceneOptions& options, const SceneCamera& camera, double frame, int width,
                    int height) {
  HeadlessGlContext gl(width, height);
  gl.bind();
  const SceneRenderer renderer(scene, options);
  std::unique_ptr<WaterTexture> water;
  if (animation && !scene.water.empty()) {
    const cv::Mat& p = animation->painting;
    const cv::Size ws = water_texture_size(scene, width, height);
    water = std::make_unique<WaterTexture>(ws.width, ws.height);
    const StrokeRenderer strokes(p, animation->background, animation->obstacles);
    water->bind();
    strokes.draw(animation->meshes(frame), {0, 0, p.cols, p.rows});
    gl.bind();
  }
  renderer.draw(camera, width, height, water ? water->texture() : 0,
                moving_poses(scene, animation, frame));
  return gl.read_pixels();
}

}  // namespace inkflow::app
