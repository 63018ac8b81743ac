// inkflow animate: the moving painting (TVCG 2016 Sec. 5.4–5.5) from a project
// file, as an MP4 or a PNG sequence.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/input_checks.h"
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
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

Command add_animate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("animate",
                                 "Animate the water of a project's painting (MP4 or PNG frames)");
  struct Args {
    std::string project, out, frames, size;
    double seconds = 10, fps = 30;
    bool loop = false;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (inkflow init)")->required();
  cmd->add_option("-o,--output", a->out, "MP4 to write (H.264)");
  cmd->add_option("--frames", a->frames, "folder to write frame_00000.png ... into");
  cmd->add_option("--seconds", a->seconds, "length (default 10)");
  cmd->add_option("--fps", a->fps, "frames per second (default 30)");
  cmd->add_option("--size", a->size, "output WxH (default: the painting, at most 1920 wide)");
  cmd->add_flag("--loop", a->loop, "make the last frame lead seamlessly into the first");
  auto* seed_opt = cmd->add_option("--seed", a->seed,
                                   "random seed: group clocks, decoration jitter, whirl track "
                                   "swaps (default: the project's, 1)");
  return [a, seed_opt]() {
    if (a->out.empty() && a->frames.empty())
      throw InputError("animate", "give -o out.mp4 and/or --frames DIR");
    if (!(a->seconds > 0 && a->seconds <= 3600))
      throw InputError("--seconds", "must lie in (0, 3600]");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    if (!a->out.empty()) {
      check_output_path(a->out);
      if (fs::path(a->out).extension() != ".mp4") throw InputError(a->out, "must end in .mp4");
    }
    if (!a->frames.empty() && fs::exists(a->frames) && !fs::is_directory(a->frames))
      throw InputError("--frames " + a->frames, "exists and is not a folder");
    const Project p = pipeline::read_project_file(a->project);
    const int frames = std::max(1, static_cast<int>(std::lround(a->seconds * a->fps)));
    StderrProgress progress;
    std::optional<int> loop;
    if (a->loop) loop = frames;
    std::optional<std::uint64_t> seed;
    if (seed_opt->count() > 0) seed = a->seed;
    const auto scene = prepare_animation(p, a->project, loop, seed, progress, a->fps);
    const cv::Mat& painting = scene->painting;
    // Output size.
    int W = painting.cols, H = painting.rows;
    if (!a->size.empty()) {
      const cv::Size sz = parse_size(a->size, "--size");
      W = sz.width, H = sz.height;
    } else if (W > 1920) {
      H = static_cast<int>(std::lround(H * 1920.0 / W)), W = 1920;
    }
    W &= ~1, H &= ~1;          // H.264 wants even sizes
    if (!a->frames.empty()) {  // made once the inputs are known good
      std::error_code ec;
      fs::create_directories(a->frames, ec);
      if (ec) throw InputError("--frames " + a->frames, "could not be made: " + ec.message());
    }
    if (scene->animated_count() == 0 && !scene->texture) std::cout << kBlankWater << "\n";
    FrameRenderer renderer(*scene, W, H);
    auto render = [&](int f) { return renderer.render(f); };
    auto write_all = [&](const std::string& mp4) {
      cv::VideoWriter vw;
      if (!mp4.empty()) {
        vw.open(mp4, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), a->fps, cv::Size(W, H));
        if (!vw.isOpened())
          vw.open(mp4, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), a->fps, cv::Size(W, H));
        if (!vw.isOpened()) throw ProcessingError(a->out + ": no MP4 encoder available");
      }
      for (int f = 0; f < frames; ++f) {
        const cv::Mat img = render(f);
        if (vw.isOpened()) vw.write(img);
        if (!a->frames.empty()) {
          char name[32];
          std::snprintf(name, sizeof(name), "frame_%05d.png", f);
          write_image((fs::path(a->frames) / name).string(), img);
        }
        if ((f & 7) == 0) progress.report("animate", static_cast<double>(f) / frames);
      }
      progress.report("animate", 1.0);
    };
    // What made the video, so a run can be reproduced: beside the MP4 and in
    // the frames folder.
    const nlohmann::json record = {{"project", a->project}, {"frames", frames},
                                   {"fps", a->fps},         {"size", {W, H}},
                                   {"loop", a->loop},       {"animation", scene->options_json()}};
    if (!a->out.empty()) check_output_path(a->out + ".json");
    if (!a->out.empty()) {
      write_atomically(a->out, write_all);
      write_json_file(a->out + ".json", record);
    } else {
      write_all("");
    }
    if (!a->frames.empty())
      write_json_file((fs::path(a->frames) / "animation.json").string(), record);
    int by_motion[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < scene->strokes.strokes.size(); ++k)
      ++by_motion[static_cast<int>(scene->timeline->motion(static_cast<int>(k)))];
    std::cout << "animated " << scene->animated_count() << " strokes (" << by_motion[1]
              << " streaming in " << scene->groups.groups.size() << " groups, " << by_motion[2]
              << " whirling, " << by_motion[3] << " rippling; " << by_motion[0] << " still), "
              << (scene->boats.empty() ? ""
                                       : std::to_string(scene->boats.size()) +
                                             (scene->boats.size() == 1 ? " boat, " : " boats, "))
              << frames << " frames at " << a->fps << " fps, " << W << "x" << H
              << (a->loop ? ", looping" : "") << " -> " << (a->out.empty() ? a->frames : a->out)
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
