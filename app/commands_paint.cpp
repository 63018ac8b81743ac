// inkflow paint: a photo or a painting painted with region-wise fields and
// curved textured brush strokes (issue 15); --init writes a starter config
// and a picture of the regions with their ids.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/paint_animation.h"
#include "app/pipeline/paint_pipeline.h"
#include "app/pipeline/video_outputs.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/field_picture.h"
#include "core/image_io.h"
#include "core/json_io.h"

namespace inkflow::app {

using namespace pipeline;
namespace fs = std::filesystem;

namespace {

std::string frame_name(const char* prefix, int index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s%06d%s", prefix, index, ext);
  return name;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path, "no such checkpoint file");
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError(path, "could not be read");
  return b;
}

template <class Args>
int paint_animation(const Args& a) {
  if (!a.field_png.empty())
    throw InputError("--field-png", "draws a still's fields: not when animating");
  if (a.config.empty()) throw InputError("paint", "give the paint config with -c paint.json");
  if (!a.png_frames.empty() && a.png_frames == a.out)
    throw InputError("--png-frames " + a.png_frames, "is also -o");
  std::vector<std::string> inputs{a.image, a.config};
  if (!a.resume.empty()) inputs.push_back(a.resume);
  std::vector<std::string> outs;
  if (!a.out.empty()) outs.push_back(a.out);
  VideoOutputs::check(outs, inputs);
  if (!a.regions.empty()) check_not_an_input(a.regions, inputs);
  if (a.checkpoint_every && *a.checkpoint_every < 1)
    throw InputError("--checkpoint-every", "must be at least 1");
  if (a.fps && !(*a.fps > 0 && *a.fps <= 1000)) throw InputError("--fps", "must be in (0, 1000]");
  if (!a.png_frames.empty() && fs::exists(a.png_frames) && !fs::is_directory(a.png_frames))
    throw InputError("--png-frames " + a.png_frames, "exists and is not a folder");
  PaintConfig config = read_paint_config(a.config);
  std::optional<cv::Size> size;
  if (!a.size.empty()) size = parse_size(a.size, "--size");
  PaintFrames frames(a.image, size, a.frames);
  const cv::Size S = frames.size();
  scale_seed_pixels(config, frames.native_size(), S);
  for (const std::string& o : outs)
    if (video_format_for_path(o) != VideoFormat::kFfv1 &&
        video_format_for_path(o) != VideoFormat::kWebp && (S.width % 2 || S.height % 2))
      throw InputError(o, std::string(video_format_name(video_format_for_path(o))) +
                              " needs an even width and height, not " + std::to_string(S.width) +
                              "x" + std::to_string(S.height) + " (choose --size)");
  const std::uint64_t seed = a.seed ? *a.seed : config.globals.seed;
  std::vector<std::unique_ptr<MaskFrames>> masks(config.selectors.size());
  for (std::size_t k = 0; k < config.selectors.size(); ++k)
    if (!config.selectors[k].mask.empty())
      masks[k] = std::make_unique<MaskFrames>(config.selectors[k].mask, S, frames.source_count());
  PaintAnimator animator(config, seed, frames.still(), S, frames.identity());
  if (!a.resume.empty()) {
    animator.resume(read_bytes(a.resume), a.resume);
    if (animator.next_frame() >= frames.count())
      throw InputError("--resume " + a.resume,
                       "goes on at frame " + std::to_string(animator.next_frame()) + ", but only " +
                           std::to_string(frames.count()) + " frames are asked for (--frames)");
  }
  const int start = animator.next_frame(), end = frames.count();
  const std::string ckpt_dir = a.checkpoint_dir.empty()
                                   ? (a.out.empty() ? a.png_frames : a.out) + ".checkpoints"
                                   : a.checkpoint_dir;
  // Every input is good: the outputs may be made.
  for (const std::string& dir : {a.png_frames, a.checkpoint_every ? ckpt_dir : std::string()}) {
    if (dir.empty()) continue;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir, "could not be made: " + ec.message());
  }
  const double fps = a.fps ? *a.fps : frames.fps();
  VideoOutputs videos(outs, {S.width, S.height, fps, end - start, false}, a.video);
  StderrProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  for (int f = start; f < end; ++f) {
    const cv::Mat image = frames.frame(f);
    std::vector<cv::Mat> m(masks.size());
    for (std::size_t k = 0; k < masks.size(); ++k)
      if (masks[k] && masks[k]->sequence()) m[k] = masks[k]->frame(f);
    const cv::Mat painting = animator.paint(image, m);
    videos.write(painting);
    if (!a.png_frames.empty()) {
      const std::string path = (fs::path(a.png_frames) / frame_name("frame_", f, ".png")).string();
      write_atomically(path, [&](const std::string& tmp) { write_image(tmp, painting); });
    }
    if (a.checkpoint_every && (f + 1) % *a.checkpoint_every == 0) {
      const std::string path = (fs::path(ckpt_dir) / frame_name("frame_", f + 1, ".ckpt")).string();
      const std::vector<std::uint8_t> bytes = animator.checkpoint();
      write_atomically(path, [&](const std::string& tmp) {
        write_bytes_checked(tmp, bytes.data(), bytes.size(), path);
      });
    }
    progress.report("paint frames", static_cast<double>(f + 1 - start) / (end - start));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json record = config.to_json();
  record["seed"] = seed;
  record["image"] = a.image;
  record["frames"] = {start, end};
  record["fps"] = fps;
  record["size"] = {S.width, S.height};
  record["strokes_last_frame"] = animator.stroke_count();
  if (!a.resume.empty()) record["resumed_from"] = a.resume;
  videos.finish(record);
  if (!a.png_frames.empty())
    write_json_file((fs::path(a.png_frames) / frame_name("paint_", start, ".json")).string(),
                    record);
  std::cout << "paint: frames " << start << ".." << end - 1 << " of " << a.image << ", " << S.width
            << "x" << S.height << ", " << animator.stroke_count() << " strokes in the last, "
            << std::fixed << std::setprecision(1) << (end - start) / std::max(1e-9, seconds)
            << " frames/s";
  if (!outs.empty()) std::cout << " -> " << a.out;
  if (!a.png_frames.empty()) std::cout << (outs.empty() ? " -> " : ", ") << a.png_frames;
  std::cout << "\n";
  return 0;
}

}  // namespace

Command add_paint_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "paint",
      "Paint an image with region-wise fluid, vortex, RBF and hybrid fields and brush "
      "strokes (--init: a starter paint.json)");
  struct Args {
    std::string image, config, out, regions, size, field_png, png_frames, checkpoint_dir, resume;
    bool init = false;
    std::optional<std::uint64_t> seed;
    std::optional<int> frames, checkpoint_every;
    std::optional<double> fps;
    VideoOptions video;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("image", a->image, "the photo or painting")->required();
  cmd->add_flag("--init", a->init, "write a starter paint.json (-o) with mean-shift regions");
  cmd->add_option("-c,--config", a->config, "paint.json");
  cmd->add_option("-o,--output", a->out,
                  "the painting (PNG); animating, the video (.mp4 .webm .mov .mkv .webp); with "
                  "--init the paint.json");
  cmd->add_option("--seed", a->seed, "seed of every random choice (default: the config's)");
  cmd->add_option("--size", a->size, "output WxH (the image is scaled to it first)");
  cmd->add_option("--regions", a->regions, "a picture of the regions with their ids");
  cmd->add_option("--field-png", a->field_png, "a LIC picture of the regions' fields");
  cmd->add_option("--frames", a->frames,
                  "animate: frames to paint (a still: required; a video: at most its own)");
  cmd->add_option("--fps", a->fps,
                  "animate: frames per second of the video (default the input's, "
                  "or 24 for a still)");
  cmd->add_option("--png-frames", a->png_frames,
                  "animate: folder to write frame_000000.png ... into (frame numbers of the film)");
  cmd->add_option("--checkpoint-every", a->checkpoint_every,
                  "animate: write the state every K frames (frame_000K.ckpt, ...)");
  cmd->add_option("--checkpoint-dir", a->checkpoint_dir,
                  "animate: where checkpoints go (default OUTPUT.checkpoints)");
  cmd->add_option("--resume", a->resume,
                  "animate: go on from a checkpoint (frames from its frame to --frames)");
  cmd->add_option("--crf", a->video.crf,
                  "animate: constant rate factor (default visually lossless)");
  return [a]() {
    const bool animate = is_video_path(a->image) || is_video_path(a->out) ||
                         fs::path(a->out).extension() == ".webp" || a->frames ||
                         !a->png_frames.empty() || !a->resume.empty() || a->checkpoint_every;
    if (animate && !a->init) {
      if (a->out.empty() && a->png_frames.empty())
        throw InputError("paint", "give -o out.mp4 and/or --png-frames DIR");
      return paint_animation(*a);
    }
    if (a->out.empty())
      throw InputError("paint", "give -o (the painting, or with --init the config)");
    std::vector<std::string> inputs{a->image, a->config};
    check_not_an_input(a->out, inputs);
    if (!a->regions.empty()) check_not_an_input(a->regions, inputs);
    if (!a->field_png.empty()) check_not_an_input(a->field_png, inputs);
    cv::Mat image = read_image_bgr(a->image);
    const cv::Size native = image.size();
    if (!a->size.empty()) {
      const cv::Size s = parse_size(a->size, "--size");
      cv::resize(image, image, s, 0, 0, cv::INTER_AREA);
    }
    OutputSet outputs;
    const std::string tmp_out = outputs.add(a->out);
    const std::string tmp_regions = a->regions.empty() ? "" : outputs.add(a->regions);
    const std::string tmp_field = a->field_png.empty() ? "" : outputs.add(a->field_png);
    if (a->init && !tmp_field.empty())
      throw InputError("--field-png", "draws a painting's fields: not with --init");
    if (a->init) {
      if (!a->config.empty()) throw InputError("--init", "writes a config: give no -c");
      const StarterConfig s = starter_paint_config(image);
      write_json_file(tmp_out, s.config);
      if (!tmp_regions.empty()) write_image(tmp_regions, region_picture(image, s.labels));
      outputs.commit();
      std::cout << "paint --init: " << s.labels.count << " regions (ids 0.." << s.labels.count - 1
                << ") -> " << a->out << "\n";
      return 0;
    }
    if (a->config.empty()) throw InputError("paint", "give the paint config with -c paint.json");
    PaintConfig config = read_paint_config(a->config);
    scale_seed_pixels(config, native, image.size());
    StderrProgress progress;
    const PaintResult r = paint_image(image, config, a->seed, progress);
    // The config in force beside the painting.
    const std::string record = a->out + ".json";
    const std::string tmp_record = outputs.add(record);
    nlohmann::json rec = config.to_json();
    if (a->seed) rec["seed"] = *a->seed;
    rec["image"] = a->image;
    rec["strokes"] = r.strokes.size();
    write_json_file(tmp_record, rec);
    write_image(tmp_out, r.painting);
    if (!tmp_regions.empty()) write_image(tmp_regions, region_picture(image, r.regions.labels));
    if (!tmp_field.empty())
      write_image(tmp_field,
                  render_field_picture(image, combined_field(r, image.size(), config.globals.cell),
                                       {}, {}, {}));
    outputs.commit();
    std::cout << "paint: " << r.regions.labels.count << " regions, " << r.strokes.size()
              << " strokes, " << image.cols << "x" << image.rows << " -> " << a->out << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
