// inkflow scene: the 2.5D scene of a project (TVCG 2016 Sec. 4.1) as glTF 2.0 binary.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/scene_pipeline.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/project.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/gltf_export.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

namespace {
constexpr double kGltfFps = 30;  ///< frames per second of the boats' keys
}  // namespace

Command add_scene_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("scene", "Build a project's 2.5D scene and write it as glTF (.glb)");
  struct Args {
    std::string project, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (its \"scene\" section)")->required();
  cmd->add_option("-o,--output", a->out, "scene.glb to write")->required();
  return [a]() {
    check_output_path(a->out);
    if (fs::path(a->out).extension() != ".glb") throw InputError(a->out, "must end in .glb");
    const Project p = pipeline::read_project_file(a->project);
    const SceneOptions so = project_scene_options(p, a->project);
    const Scene scene = project_scene(p, a->project, so);
    const cv::Mat& painting = scene.painting;
    const GltfCamera camera = default_camera(scene, so);
    // The project, relative to the GLB's folder, so `inkflow view scene.glb`
    // finds the strokes that animate its water.
    const fs::path glb_dir = fs::absolute(fs::path(a->out)).parent_path();
    const std::string project_rel =
        fs::relative(fs::absolute(fs::path(a->project)), glb_dir).generic_string();
    nlohmann::json extras = {{"project", project_rel},
                             {"painting", p.painting},
                             {"painting_size", {painting.cols, painting.rows}},
                             {"water_depth", p.water_depth},
                             {"options", so.to_json()}};
    std::vector<GltfLayer> layers = scene_layers(scene, so);
    // Boats: their trips as the node's translation, a key every frame (so the
    // wrap from an open path's end to its start is a jump of one frame).
    const ProjectBoats boats = project_boats(p, a->project, painting, kGltfFps);
    int moving = 0;
    for (std::size_t b = 0; b < boats.boats.size(); ++b) {
      const int k = boats.sprites[b].scene_object;
      if (k < 0) continue;
      GltfLayer* layer = nullptr;
      for (auto& l : layers)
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
      ++moving;
    }
    write_glb(a->out, layers, camera, extras);
    std::size_t triangles = 0;
    double min_angle = 180;
    for (const auto& ob : scene.objects) {
      triangles += ob.mesh.triangles.size();
      min_angle = std::min(min_angle, ob.mesh.min_angle_deg());
    }
    std::cout << "scene: " << scene.objects.size() << " objects (" << triangles
              << " triangles, smallest angle " << min_angle << " deg)"
              << (moving == 1  ? ", 1 moving along its path"
                  : moving > 1 ? ", " + std::to_string(moving) + " moving along their paths"
                               : "")
              << (scene.water.empty() ? "" : ", a flow plane") << ", the background -> " << a->out
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
