// inkflow animate: the moving painting (TVCG 2016 Sec. 5.4–5.5) from a project
// file, as video files (FFmpeg: H.264, VP9, ProRes, FFV1, WebP) and/or a PNG
// sequence.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/output_size.h"
#include "app/pipeline/video_outputs.h"
#include "app/stderr_progress.h"
#include "core/animation/background.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/project.h"
#include "core/stroke_io.h"
#include "core/video_writer.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

Command add_animate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "animate", "Animate the water of a project's painting (video files and/or PNG frames)");
  struct Args {
    std::string project, frames, size, fit = "pad";
    std::vector<std::string> outs;
    double seconds = 10, fps = 30;
    bool loop = false;
    std::uint64_t seed = 1;
    VideoOptions video;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (inkflow init)")->required();
  cmd->add_option("-o,--output", a->outs,
                  "video to write, by extension: .mp4 H.264, .webm VP9, .mov ProRes, .mkv FFV1, "
                  ".webp animated preview (repeat -o for several)");
  cmd->add_option("--frames", a->frames, "folder to write frame_00000.png ... into");
  cmd->add_option("--seconds", a->seconds, "length (default 10)");
  cmd->add_option("--fps", a->fps, "frames per second (default 30)");
  cmd->add_option("--size", a->size,
                  "output WxH; the painting keeps its aspect ratio (see --fit; default: the "
                  "painting, at most 1920 wide)");
  cmd->add_option("--fit", a->fit,
                  "how the painting goes into --size: pad (centred on black bars, exactly WxH; "
                  "default) or fit (the fitted size itself)");
  cmd->add_flag("--loop", a->loop, "make the last frame lead seamlessly into the first");
  cmd->add_option("--crf", a->video.crf,
                  "quality: H.264 0..51, VP9 0..63, lower is better (default: visually lossless, "
                  "10 H.264, 20 VP9)");
  cmd->add_option("--preset", a->video.preset, "x264 speed preset (default fast)");
  cmd->add_option("--keyframe-seconds", a->video.keyframe_seconds,
                  "seconds between keyframes (default: one keyframe for loops and clips up to "
                  "20 s, else every 10 s)");
  auto* seed_opt = cmd->add_option("--seed", a->seed,
                                   "random seed: group clocks, decoration jitter, whirl track "
                                   "swaps (default: the project's, 1)");
  return [a, seed_opt]() {
    if (a->outs.empty() && a->frames.empty())
      throw InputError("animate", "give -o out.mp4 and/or --frames DIR");
    if (!(a->seconds > 0 && a->seconds <= 3600))
      throw InputError("--seconds", "must lie in (0, 3600]");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    if (a->fit != "pad" && a->fit != "fit")
      throw InputError("--fit " + a->fit, "must be pad or fit");
    validate_options(a->video, "animate options");
    VideoOutputs::check(a->outs, {a->project});
    if (!a->frames.empty() && fs::exists(a->frames) && !fs::is_directory(a->frames))
      throw InputError("--frames " + a->frames, "exists and is not a folder");
    const Project p = pipeline::read_project_file(a->project);
    VideoOutputs::check(a->outs, project_inputs(p, a->project));
    const int frames = std::max(1, static_cast<int>(std::lround(a->seconds * a->fps)));
    std::optional<cv::Size> asked;
    if (!a->size.empty()) asked = parse_size(a->size, "--size");
    StderrProgress progress;
    std::optional<int> loop;
    if (a->loop) loop = frames;
    std::optional<std::uint64_t> seed;
    if (seed_opt->count() > 0) seed = a->seed;
    const auto scene = prepare_animation(p, a->project, loop, seed, progress, a->fps);
    const cv::Mat& painting = scene->painting;
    // Output size: the painting's aspect ratio is kept; even sizes for the codecs.
    const OutputFrame frame =
        output_frame(painting.size(), asked, a->fit == "fit" ? FitMode::kFit : FitMode::kPad, true);
    const int W = frame.frame.width, H = frame.frame.height;
    if (!a->frames.empty()) {  // made once the inputs are known good
      std::error_code ec;
      fs::create_directories(a->frames, ec);
      if (ec) throw InputError("--frames " + a->frames, "could not be made: " + ec.message());
    }
    if (scene->animated_count() == 0)
      std::cout << no_water_strokes_note(scene->texture != nullptr) << "\n";
    FrameRenderer renderer(*scene, frame.content.width, frame.content.height);
    // Every output appears together at the end, or none does.
    VideoOutputs videos(a->outs, {W, H, a->fps, frames, a->loop}, a->video);
    for (int f = 0; f < frames; ++f) {
      const cv::Mat img = place_in_frame(renderer.render(f), frame);
      videos.write(img);
      if (!a->frames.empty()) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%05d.png", f);
        write_image((fs::path(a->frames) / name).string(), img);
      }
      if ((f & 7) == 0) progress.report("animate", static_cast<double>(f) / frames);
    }
    progress.report("animate", 1.0);
    // What made the video, so a run can be reproduced: beside each video and
    // in the frames folder.
    nlohmann::json record = {
        {"project", a->project},
        {"frames", frames},
        {"fps", a->fps},
        {"size", {W, H}},
        {"content", {frame.content.x, frame.content.y, frame.content.width, frame.content.height}},
        {"loop", a->loop},
        {"animation", scene->options_json()}};
    videos.finish(record);
    if (!a->frames.empty())
      write_json_file((fs::path(a->frames) / "animation.json").string(), record);
    int by_motion[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < scene->strokes.strokes.size(); ++k)
      ++by_motion[static_cast<int>(scene->timeline->motion(static_cast<int>(k)))];
    std::string dest;
    for (const auto& o : a->outs) dest += (dest.empty() ? "" : ", ") + o;
    if (!a->frames.empty()) dest += (dest.empty() ? "" : ", ") + a->frames;
    std::cout << "animated " << scene->animated_count() << " strokes (" << by_motion[1]
              << " streaming in " << scene->groups.groups.size() << " groups, " << by_motion[2]
              << " whirling, " << by_motion[3] << " rippling; " << by_motion[0] << " still), "
              << (scene->boats.empty() ? ""
                                       : std::to_string(scene->boats.size()) +
                                             (scene->boats.size() == 1 ? " boat, " : " boats, "))
              << (scene->texture ? "the water's ripple net as a texture (animation.texture), " : "")
              << frames << " frames at " << a->fps << " fps, " << W << "x" << H
              << (a->loop ? ", looping" : "") << " -> " << dest << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
