#include "app/pipeline/scene_pipeline.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/polygon_mask.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/scene_gltf.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::pipeline {

Scene project_scene(const Project& p, const std::string& path, const SceneOptions& options) {
  // No objects: the painting as one plane (the viewer's scribble tool makes the first).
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
      fill_polygon(scene.water, ob.mesh.outline, 0);
    }
  return scene;
}

ScribbleResult add_scribbled_object(Project& p, const std::string& path,
                                    const SceneOptions& options, const Polyline& points) {
  Project q = p;
  SceneObjectSpec spec;
  int n = static_cast<int>(q.scene_objects.size()) + 1;
  auto taken = [&](const std::string& name) {
    for (const auto& o : q.scene_objects)
      if (o.name == name) return true;
    return false;
  };
  while (taken("object " + std::to_string(n))) ++n;
  spec.name = "object " + std::to_string(n);
  for (const Vec2& v : points)
    spec.scribble.push_back({std::round(v.x * 10) / 10, std::round(v.y * 10) / 10});
  q.scene_objects.push_back(spec);
  try {
    Scene sc = project_scene(q, path, options);
    nlohmann::json j = read_json_file(path);
    nlohmann::json pts = nlohmann::json::array();
    for (const Vec2& v : spec.scribble) pts.push_back({v.x, v.y});
    j["scene"]["objects"].push_back({{"name", spec.name},
                                     {"scribble", pts},
                                     {"depth", spec.depth},
                                     {"heights", nlohmann::json::array()}});
    write_json_file(path, j, 2);
    p = q;
    const auto& ob = sc.objects.back();
    std::ostringstream msg;
    msg << "added \"" << spec.name << "\" (" << points.size() << " points, an outline of "
        << ob.outline.size() << ", " << ob.mesh.triangles.size() << " triangles, depth "
        << spec.depth << " px) to " << path;
    return {msg.str(), std::move(sc)};
  } catch (const InputError& e) {
    return {std::string("not added: ") + e.what(), std::nullopt};
  }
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

SceneGlb scene_glb(const Project& p, const std::string& project_path, const Scene& scene,
                   const SceneOptions& so, const std::string& glb_path) {
  namespace fs = std::filesystem;
  constexpr double kGltfFps = 30;  // frames per second of the boats' keys
  const cv::Mat& painting = scene.painting;
  SceneGlb g;
  g.camera = default_camera(scene, so);
  // The project, relative to the GLB's folder, so `inkflow view scene.glb`
  // finds the strokes that animate its water.
  const fs::path glb_dir = fs::absolute(fs::path(glb_path)).parent_path();
  const std::string project_rel =
      fs::relative(fs::absolute(fs::path(project_path)), glb_dir).generic_string();
  g.extras = {{"project", project_rel},
              {"painting", p.painting},
              {"painting_size", {painting.cols, painting.rows}},
              {"water_depth", p.water_depth},
              {"options", so.to_json()}};
  g.layers = scene_layers(scene, so);
  // Boats: their trips as the node's translation, a key every frame (so the
  // wrap from an open path's end to its start is a jump of one frame).
  const ProjectBoats boats = project_boats(p, project_path, painting, kGltfFps);
  for (std::size_t b = 0; b < boats.boats.size(); ++b) {
    const int k = boats.sprites[b].scene_object;
    if (k < 0) continue;
    GltfLayer* layer = nullptr;
    for (auto& l : g.layers)
      if (l.extras.value("kind", std::string()) == "object" && l.name == scene.objects[k].name)
        layer = &l;
    if (!layer) continue;
    const BoatMotion motion(boats.boats[b], 0, BoatWakeOptions().fade_frames);
    const double end = boats.boats[b].start + motion.trip_frames();
    for (double f = 0;; f += 1) {
      const double fr = std::min(f, end - 1e-6);
      const BoatPose pose = motion.at(fr);
      layer->key_times.push_back(fr / kGltfFps);
      layer->key_translations.push_back(
          {pose.offset.x * so.units_per_pixel, -pose.offset.y * so.units_per_pixel, 0.0});
      if (fr >= end - 1e-6) break;
    }
    layer->extras["trip_seconds"] = motion.trip_frames() / kGltfFps;
    ++g.moving;
  }
  return g;
}

struct ShotRenderer::Impl {
  const Scene& scene;
  const AnimationScene* animation;
  int width, height;
  HeadlessGlContext gl;
  std::unique_ptr<SceneRenderer> renderer;
  std::unique_ptr<WaterTexture> water;
  std::unique_ptr<StrokeRenderer> strokes;
  cv::Mat base;  ///< the background with the water's texture at the frame

  Impl(const Scene& s, const AnimationScene* a, int w, int h)
      : scene(s), animation(a), width(w), height(h), gl(w, h) {}
};

ShotRenderer::ShotRenderer(const Scene& scene, const AnimationScene* animation,
                           const SceneOptions& options, int width, int height)
    : impl_(std::make_unique<Impl>(scene, animation, width, height)) {
  Impl& m = *impl_;
  m.gl.bind();
  m.renderer = std::make_unique<SceneRenderer>(scene, options);
  if (animation && !scene.water.empty()) {
    const cv::Mat& p = animation->painting;
    const cv::Size ws = water_texture_size(scene, width, height);
    m.water = std::make_unique<WaterTexture>(ws.width, ws.height);
    m.strokes = std::make_unique<StrokeRenderer>(p, animation->background, animation->keep_out,
                                                 animation->ink_share);
    m.strokes->set_copy_size(ws.width, ws.height);
    if (animation->texture) m.base = animation->background.clone();
  }
}

ShotRenderer::~ShotRenderer() = default;

cv::Mat ShotRenderer::render(const SceneCamera& camera, double frame) {
  Impl& m = *impl_;
  m.gl.bind();
  if (m.water) {
    const AnimationScene& a = *m.animation;
    if (a.texture) {
      a.texture->apply(frame, m.base);
      m.strokes->update_background(m.base, a.texture->box());
    }
    m.water->bind();
    m.strokes->draw(a.meshes(frame), {0, 0, a.painting.cols, a.painting.rows});
    m.gl.bind();
  }
  m.renderer->draw(camera, m.width, m.height, m.water ? m.water->texture() : 0,
                   moving_poses(m.scene, m.animation, frame));
  return m.gl.read_pixels();
}

cv::Mat render_shot(const Scene& scene, const AnimationScene* animation,
                    const SceneOptions& options, const SceneCamera& camera, double frame, int width,
                    int height) {
  ShotRenderer r(scene, animation, options, width, height);
  return r.render(camera, frame);
}

}  // namespace inkflow::pipeline
