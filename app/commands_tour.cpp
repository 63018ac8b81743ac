// inkflow tour: a camera move through a project's 2.5D scene with the water
// animated (issue 13, "Tours"), as video files and/or PNG frames. Preset
// moves go there and back and the water loops with them, so a tour loops
// seamlessly on an exhibit's player.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/camera_tour.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/scene_pipeline.h"
#include "app/pipeline/video_outputs.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/video_writer.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

Command add_tour_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tour", "Render a camera move through a project's 2.5D scene, the water animated, to video");
  struct Args {
    std::string project, path = "dolly", frames, size = "1280x720";
    std::vector<std::string> outs;
    double seconds = 10, fps = 30, fov = 45;
    std::uint64_t seed = 1;
    VideoOptions video;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (its \"scene\" section)")->required();
  cmd->add_option("--path", a->path,
                  "dolly (towards the painting and back), orbit (20 degrees each side), pan "
                  "(15% of the width each side), or keys.json ({\"keys\": [{\"time\": s, "
                  "\"camera\": [px,py,pz,tx,ty,tz], \"fov\": deg}, ...]}, scene units as shot "
                  "--camera); default dolly");
  cmd->add_option("-o,--output", a->outs,
                  "video to write (.mp4, .webm, .mov, .mkv, .webp; repeat -o for several)");
  cmd->add_option("--frames", a->frames, "folder to write frame_00000.png ... into");
  cmd->add_option("--seconds", a->seconds,
                  "length (default 10; with keys.json, 0 = the last key's time)");
  cmd->add_option("--fps", a->fps, "frames per second (default 30)");
  cmd->add_option("--fov", a->fov, "vertical field of view of the presets, degrees (default 45)");
  cmd->add_option("--size", a->size, "WxH (default 1280x720)");
  cmd->add_option("--crf", a->video.crf, "video quality (see animate --crf)");
  cmd->add_option("--seed", a->seed, "random seed of the animation (default 1)");
  return [a]() {
    if (a->outs.empty() && a->frames.empty())
      throw InputError("tour", "give -o tour.mp4 and/or --frames DIR");
    if (!(a->seconds >= 0 && a->seconds <= 3600))
      throw InputError("--seconds", "must lie in [0, 3600]");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    if (!(a->fov > 1 && a->fov < 170)) throw InputError("--fov", "must lie in (1, 170) degrees");
    validate_options(a->video, "tour options");
    const cv::Size size = parse_size(a->size, "--size");
    const int W = size.width & ~1, H = size.height & ~1;
    VideoOutputs::check(a->outs, {a->project, a->path});
    if (!a->frames.empty() && fs::exists(a->frames) && !fs::is_directory(a->frames))
      throw InputError("--frames " + a->frames, "exists and is not a folder");
    const std::optional<TourPath> preset = tour_preset(a->path);
    CameraTour tour;
    if (!preset) {
      if (!fs::is_regular_file(a->path))
        throw InputError("--path " + a->path,
                         "is neither dolly, orbit, pan nor a keyframes file that exists");
      tour = read_tour_keys(a->path, a->seconds);
    } else if (a->seconds <= 0) {
      throw InputError("--seconds", "must be > 0 for a preset path");
    }
    const Project p = pipeline::read_project_file(a->project);
    VideoOutputs::check(a->outs, project_inputs(p, a->project));
    const SceneOptions so = project_scene_options(p, a->project);
    const Scene scene = project_scene(p, a->project, so);
    SceneCamera start = camera_from(default_camera(scene, so));
    start.fov_deg = a->fov;
    if (preset) {
      tour = preset_tour(*preset, start, scene.painting.cols * so.units_per_pixel, a->seconds);
    } else {
      for (auto& k : tour.keys) k.camera.znear = start.znear, k.camera.zfar = start.zfar;
    }
    const int frames = std::max(1, static_cast<int>(std::lround(tour.seconds * a->fps)));
    // Preset tours loop: the water loops with them.
    const bool loop = preset.has_value();
    StderrProgress progress;
    std::unique_ptr<AnimationScene> animation;
    if (!scene.water.empty())
      animation = prepare_animation(p, a->project, loop ? std::optional<int>(frames) : std::nullopt,
                                    a->seed, progress, a->fps);
    if (!a->frames.empty()) {
      std::error_code ec;
      fs::create_directories(a->frames, ec);
      if (ec) throw InputError("--frames " + a->frames, "could not be made: " + ec.message());
    }
    VideoOutputs videos(a->outs, {W, H, a->fps, frames, loop}, a->video);
    ShotRenderer renderer(scene, animation.get(), so, W, H);
    for (int f = 0; f < frames; ++f) {
      const cv::Mat img = renderer.render(tour.at(f / a->fps), f);
      videos.write(img);
      if (!a->frames.empty()) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%05d.png", f);
        write_image((fs::path(a->frames) / name).string(), img);
      }
      if ((f & 7) == 0) progress.report("tour", static_cast<double>(f) / frames);
    }
    progress.report("tour", 1.0);
    const nlohmann::json record = {
        {"project", a->project}, {"path", a->path}, {"seconds", tour.seconds},
        {"frames", frames},      {"fps", a->fps},   {"size", {W, H}},
        {"loop", loop},          {"seed", a->seed}};
    videos.finish(record);
    if (!a->frames.empty()) write_json_file((fs::path(a->frames) / "tour.json").string(), record);
    std::cout << "tour: " << a->path << ", " << frames << " frames at " << a->fps << " fps, " << W
              << "x" << H << (loop ? ", looping" : "") << ", " << scene.objects.size() << " objects"
              << (animation ? ", the water animated" : ", no water") << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
