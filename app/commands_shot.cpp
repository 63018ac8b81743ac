// inkflow shot: one headless picture of a project's 2.5D scene from a camera,
// with the water animated to a given time (issue 5).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/scene_pipeline.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/progress.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow::app {

using namespace pipeline;

namespace {

/// "x,y,z,tx,ty,tz" -> a camera position and target (scene units).
std::optional<std::array<double, 6>> parse_six(const std::string& text) {
  std::array<double, 6> v{};
  std::istringstream s(text);
  for (int k = 0; k < 6; ++k) {
    if (!(s >> v[k]) || !std::isfinite(v[k])) return std::nullopt;
    if (k < 5) {
      char c = 0;
      if (!(s >> c) || c != ',') return std::nullopt;
    }
  }
  std::string rest;
  if (s >> rest) return std::nullopt;
  return v;
}

}  // namespace

Command add_shot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "shot", "Render a project's 2.5D scene from a camera at a time, headless, to a PNG");
  struct Args {
    std::string project, out, camera, camera_px, size = "1280x720";
    double time = 0, fov = 45, fps = 30;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (its \"scene\" section)")->required();
  cmd->add_option("-o,--output", a->out, "shot.png to write")->required();
  cmd->add_option("--camera", a->camera,
                  "px,py,pz,tx,ty,tz: camera position and target in scene units (x right, y up, "
                  "z towards the viewer; 1 unit = 100 painting px); default: facing the painting");
  cmd->add_option("--camera-px", a->camera_px,
                  "px,py,pz,tx,ty,tz: the camera in painting pixels like every other coordinate "
                  "(x right, y down from the top-left corner, z towards the viewer)");
  cmd->add_option("--time", a->time, "seconds into the animation (default 0: the painting)");
  cmd->add_option("--fps", a->fps, "frames per second of the animation (default 30)");
  cmd->add_option("--fov", a->fov, "vertical field of view, degrees (default 45)");
  cmd->add_option("--size", a->size, "WxH (default 1280x720)");
  cmd->add_option("--seed", a->seed, "random seed of the animation (default 1)");
  return [a]() {
    check_output_path(a->out);
    if (!(a->time >= 0 && a->time <= 3600)) throw InputError("--time", "must lie in [0, 3600]");
    if (!(a->fov > 1 && a->fov < 170)) throw InputError("--fov", "must lie in (1, 170) degrees");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    const cv::Size size = parse_size(a->size, "--size");
    const int W = size.width, H = size.height;
    const Project p = pipeline::read_project_file(a->project);
    check_not_an_input(a->out, project_inputs(p, a->project));
    const SceneOptions so = project_scene_options(p, a->project);
    const Scene scene = project_scene(p, a->project, so);
    SceneCamera camera = camera_from(default_camera(scene, so));
    if (!a->camera.empty()) {
      const auto v = parse_six(a->camera);
      if (!v) throw InputError("--camera " + a->camera, "expected six numbers px,py,pz,tx,ty,tz");
      camera.position = {(*v)[0], (*v)[1], (*v)[2]};
      camera.target = {(*v)[3], (*v)[4], (*v)[5]};
      if (distance(Vec2{(*v)[0], (*v)[1]}, Vec2{(*v)[3], (*v)[4]}) < 1e-9 && (*v)[2] == (*v)[5])
        throw InputError("--camera " + a->camera, "the camera's position is its target");
    }
    if (!a->camera_px.empty()) {
      if (!a->camera.empty())
        throw InputError("--camera-px", "give the camera once: --camera or --camera-px");
      const auto v = parse_six(a->camera_px);
      if (!v)
        throw InputError("--camera-px " + a->camera_px, "expected six numbers px,py,pz,tx,ty,tz");
      const double u = so.units_per_pixel;
      camera.position = {(*v)[0] * u, -(*v)[1] * u, (*v)[2] * u};
      camera.target = {(*v)[3] * u, -(*v)[4] * u, (*v)[5] * u};
      if ((*v)[0] == (*v)[3] && (*v)[1] == (*v)[4] && (*v)[2] == (*v)[5])
        throw InputError("--camera-px " + a->camera_px, "the camera's position is its target");
    }
    camera.fov_deg = a->fov;
    std::unique_ptr<AnimationScene> animation;
    if (!scene.water.empty()) {
      StderrProgress progress;
      animation = prepare_animation(p, a->project, std::nullopt, a->seed, progress, a->fps);
    }
    const cv::Mat shot = render_shot(scene, animation.get(), so, camera, a->time * a->fps, W, H);
    write_image(a->out, shot);
    std::cout << "shot: " << scene.objects.size() << " objects"
              << (animation ? ", water at frame " + std::to_string(std::lround(a->time * a->fps))
                            : std::string(", no water"))
              << ", " << W << "x" << H << " -> " << a->out << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
