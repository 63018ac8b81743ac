// inkflow animate: the moving painting (TVCG 2016 Sec. 5.4–5.5) from a project
// file, as an MP4 or a PNG sequence.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "app/commands.h"
#include "app/input_checks.h"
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

namespace fs = std::filesystem;

namespace {

nlohmann::json animation_schema() {
  return {{"groups", PatternGroupOptions().to_json()}, {"timeline", TimelineOptions().to_json()}};
}

void read_animation(const nlohmann::json& j, PatternGroupOptions& g, TimelineOptions& t) {
  auto take = [](const nlohmann::json& o, const char* key, auto& target) {
    json_take(o, key, target);
  };
  if (j.contains("groups")) {
    const auto& o = j["groups"];
    take(o, "t_main", g.t_main);
    take(o, "n_stroke", g.n_stroke);
    take(o, "max_advect_steps", g.max_advect_steps);
    take(o, "transition_fraction", g.transition_fraction);
    take(o, "distance_weight", g.distance_weight);
  }
  if (j.contains("timeline")) {
    const auto& o = j["timeline"];
    take(o, "hold_frames", t.hold_frames);
    take(o, "edge_frames", t.edge_frames);
    if (o.contains("fading")) {
      const auto& f = o["fading"];
      take(f, "base_period", t.fading.base_period);
      take(f, "period_per_pixel", t.fading.period_per_pixel);
      take(f, "max_period", t.fading.max_period);
      take(f, "segment_delay", t.fading.segment_delay);
      take(f, "min_segment", t.fading.min_segment);
    }
    if (o.contains("track")) {
      take(o["track"], "max_frames", t.track.max_frames);
      take(o["track"], "min_speed", t.track.min_speed);
    }
  }
}

}  // namespace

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
  cmd->add_option("--seed", a->seed, "random seed (recorded; the animation is deterministic)");
  return [a]() {
    if (a->out.empty() && a->frames.empty())
      throw InputError("animate", "give -o out.mp4 and/or --frames DIR");
    if (!(a->seconds > 0 && a->seconds <= 3600))
      throw InputError("--seconds", "must lie in (0, 3600]");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    if (!a->out.empty()) {
      check_output_path(a->out);
      if (fs::path(a->out).extension() != ".mp4") throw InputError(a->out, "must end in .mp4");
    }
    if (!a->frames.empty() && !fs::is_directory(a->frames))
      throw InputError("--frames " + a->frames, "is not an existing folder");
    const Project p = read_project(a->project, ExtractOptions().to_json(), animation_schema());
    PatternGroupOptions go;
    TimelineOptions to;
    read_animation(p.animation, go, to);
    const int frames = std::max(1, static_cast<int>(std::lround(a->seconds * a->fps)));
    if (a->loop) to.loop_frames = frames;
    StderrProgress progress;
    const cv::Mat painting = read_image_bgr(p.resolve(p.painting));
    FlowRegions regions{p.regions, p.polygons};
    validate_regions(regions, painting.cols, painting.rows, a->project + ": regions",
                     a->project + ": polygons");
    // Strokes: cached or extracted now.
    StrokeSet set;
    if (!p.strokes.empty()) {
      set = read_strokes_file(p.resolve(p.strokes));
      check_strokes_fit(set, painting, p.resolve(p.strokes));
    } else {
      set = extract_strokes(painting, regions, ExtractOptions().with_json(p.extraction, a->project),
                            &progress);
    }
    // Obstacles: the mask, the polygons and (optionally) the extracted ink masses.
    cv::Mat mask = cv::Mat::zeros(painting.size(), CV_8U);
    if (!p.obstacle_mask.empty()) {
      const cv::Mat m = read_image_gray(p.resolve(p.obstacle_mask));
      check_same_size(m, painting, p.resolve(p.obstacle_mask));
      mask |= m > 0;
    }
    for (const auto& poly : p.obstacle_polygons) {
      std::vector<std::vector<cv::Point>> pts(1);
      for (const auto& v : poly) pts[0].emplace_back(cvRound(v.x), cvRound(v.y));
      cv::fillPoly(mask, pts, cv::Scalar(255));
    }
    if (p.extracted_obstacles) mask |= obstacle_mask_from_strokes(set);
    const cv::Mat rmask = region_mask(regions, painting.cols, painting.rows);
    const cv::Rect rb = cv::boundingRect(rmask);
    const Rect field_rect{rb.x, rb.y, rb.width, rb.height};
    const FieldResult field = build_field(set, field_rect, mask, p.scribbles, p.field, progress);
    const PatternGroups groups = group_strokes(set.strokes, field.field, field.regions, go);
    std::vector<unsigned char> blocked = field.solid;
    const auto circ = circulating_mask(field.field, field.regions);
    for (std::size_t c = 0; c < blocked.size(); ++c) blocked[c] = blocked[c] || circ[c];
    const StrokeTimeline timeline(set.strokes, groups, field.field, blocked, to);
    // The background: the animated strokes inpainted away.
    std::vector<SkeletalStroke> moving;
    for (std::size_t k = 0; k < set.strokes.size(); ++k)
      if (groups.group_of[k] >= 0) moving.push_back(set.strokes[k]);
    const cv::Mat background = inpaint_strokes(painting, moving);
    // Output size.
    int W = painting.cols, H = painting.rows;
    if (!a->size.empty()) {
      char x = 0;
      std::istringstream s(a->size);
      if (!(s >> W >> x >> H) || x != 'x' || W < 16 || H < 16 || W > 7680 || H > 4320)
        throw InputError("--size " + a->size, "expected WxH between 16x16 and 7680x4320");
    } else if (W > 1920) {
      H = static_cast<int>(std::lround(H * 1920.0 / W)), W = 1920;
    }
    W &= ~1, H &= ~1;  // H.264 wants even sizes
    HeadlessGlContext gl(W, H);
    gl.bind();
    const StrokeRenderer renderer(painting, background);
    cv::Mat outside;  // pixels outside the flow region never change
    cv::resize(painting, outside, cv::Size(W, H), 0, 0, cv::INTER_AREA);
    cv::Mat inside;
    cv::resize(rmask, inside, cv::Size(W, H), 0, 0, cv::INTER_NEAREST);
    const Rect view{0, 0, painting.cols, painting.rows};
    auto render = [&](int f) {
      std::vector<StrokeMesh> meshes;
      for (int k = 0; k < static_cast<int>(set.strokes.size()); ++k)
        if (groups.group_of[k] < 0) meshes.push_back(painted_mesh(set.strokes[k]));
      for (const auto& in : timeline.at(f))
        meshes.push_back(instance_mesh(set.strokes[in.stroke], in));
      renderer.draw(meshes, view);
      cv::Mat img = gl.read_pixels();
      outside.copyTo(img, inside == 0);
      return img;
    };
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
    if (!a->out.empty()) {
      write_atomically(a->out, write_all);
    } else {
      write_all("");
    }
    std::cout << "animated " << moving.size() << " strokes in " << groups.groups.size()
              << " groups, " << frames << " frames at " << a->fps << " fps, " << W << "x" << H
              << (a->loop ? ", looping" : "") << " -> " << (a->out.empty() ? a->frames : a->out)
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
