// Painterly animation (issue 16) on the bundled samples: a film cut at a
// checkpoint paints the same frames as one run; a still's non-fluid regions
// hold still while its sky moves; on the bundled clip consecutive frames
// differ by at most 1.5x what the video's own frames do; a checkpoint from
// another config is refused, naming what differs.
#include "app/pipeline/paint_animation.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/video_reader.h"

namespace inkflow::pipeline {
namespace {

const std::string kSamples = std::string(INKFLOW_SOURCE_DIR) + "/samples";

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask = cv::Mat()) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  d.convertTo(d, CV_32F);
  const cv::Scalar m = mask.empty() ? cv::mean(d) : cv::mean(d, mask);
  return (m[0] + m[1] + m[2]) / 3.0;
}

/// The Starry Night at 256 px wide with its paint.json (a vortex sky, a
/// hybrid cypress, the village in straight gradient strokes).
struct Starry {
  PaintConfig config = read_paint_config(kSamples + "/starry_night/paint.json");
  cv::Mat image;
  Starry() {
    config.globals.animation.fade_frames = 4;
    PaintFrames f(kSamples + "/starry_night/starry_night.jpg", cv::Size(256, 202), 1);
    image = f.frame(0);
  }
};

TEST(PaintAnimation, ACheckpointedFilmPaintsTheSameFrames) {
  Starry s;
  const std::vector<cv::Mat> none(s.config.selectors.size());
  PaintAnimator whole(s.config, 5, true, s.image.size(), "starry");
  std::vector<cv::Mat> frames;
  std::vector<std::uint8_t> at4;
  for (int f = 0; f < 8; ++f) {
    frames.push_back(whole.paint(s.image, none));
    if (f == 3) at4 = whole.checkpoint();
  }
  PaintAnimator second(s.config, 5, true, s.image.size(), "starry");
  second.resume(at4, "frame_000004.ckpt");
  EXPECT_EQ(second.next_frame(), 4);
  double worst = 0;
  for (int f = 4; f < 8; ++f) {
    const cv::Mat p = second.paint(s.image, none);
    worst = std::max(worst, cv::norm(p, frames[f], cv::NORM_INF));
  }
  // And the frames moved: the check is not of a still picture.
  const double moved = mean_abs_diff(frames[4], frames[7]);
  std::printf(
      "checkpoint at frame 4 of 8: largest pixel difference %.0f; frames 4..7 differ by "
      "%.2f grey\n",
      worst, moved);
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(moved, 0.5);

  // Another config (or seed) is refused, naming what differs.
  PaintConfig other = s.config;
  other.globals.animation.fade_frames = 6;
  PaintAnimator third(other, 5, true, s.image.size(), "starry");
  try {
    third.resume(at4, "frame_000004.ckpt");
    FAIL() << "resumed from another config's checkpoint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000004.ckpt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fade_frames"), std::string::npos) << e.what();
  }
  PaintAnimator fourth(s.config, 6, true, s.image.size(), "starry");
  EXPECT_THROW(fourth.resume(at4, "x.ckpt"), InputError);
  EXPECT_THROW(fourth.resume({1, 2, 3}, "x.ckpt"), InputError);
}

TEST(PaintAnimation, AStillsNonFluidRegionsHoldStillWhileItsSkyMoves) {
  Starry s;
  const std::vector<cv::Mat> none(s.config.selectors.size());
  PaintAnimator a(s.config, 1, true, s.image.size(), "starry");
  std::vector<cv::Mat> frames;
  for (int f = 0; f < 72; ++f) frames.push_back(a.paint(s.image, none));
  cv::Mat still = cv::Mat::zeros(s.image.size(), CV_8U);
  const std::vector<bool> fluid = a.fluid_regions();
  for (int k = 0; k < static_cast<int>(fluid.size()); ++k)
    if (!fluid[k]) still.setTo(255, a.labels() == k);
  ASSERT_GT(cv::countNonZero(still), 1000);
  double still_mad = 0, worst = 0, fluid_mad = 0;
  const int n = static_cast<int>(frames.size());
  for (int f = 1; f < n; ++f) {
    still_mad += mean_abs_diff(frames[f - 1], frames[f], still) / (n - 1);
    fluid_mad += mean_abs_diff(frames[f - 1], frames[f], still == 0) / (n - 1);
    cv::Mat d;
    cv::absdiff(frames[f - 1], frames[f], d);
    std::vector<cv::Mat> ch;
    cv::split(d, ch);
    double m = 0;
    cv::minMaxLoc(cv::max(cv::max(ch[0], ch[1]), ch[2]), nullptr, &m, nullptr, nullptr, still);
    worst = std::max(worst, m);
  }
  std::printf(
      "still animation, %d frames: consecutive frames differ by %.3f grey in the "
      "non-fluid regions (%.1f%% of the picture; largest change %.0f), %.2f grey in the fluid "
      "ones\n",
      n, still_mad, 100.0 * cv::countNonZero(still) / still.total(), worst, fluid_mad);
  // The issue's bound is 0.5 grey; the non-fluid regions show their own
  // strokes only (animation.still_clip), so no pixel of them changes at all.
  EXPECT_LE(still_mad, 0.5);
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(fluid_mad, 1.0);

  // Without the clip, fluid strokes reaching over the border still change
  // them (the reason for the clip).
  PaintConfig unclipped = s.config;
  unclipped.globals.animation.still_clip = false;
  PaintAnimator b(unclipped, 1, true, s.image.size(), "starry");
  cv::Mat first = b.paint(s.image, none), last;
  for (int f = 1; f < 12; ++f) last = b.paint(s.image, none);
  const double drift = mean_abs_diff(first, last, still);
  std::printf("without still_clip: frames 0 and 11 differ by %.3f grey in the non-fluid regions\n",
              drift);
  EXPECT_GT(drift, 0.05);
}

/// A textured picture: blurred colour noise, contrast raised.
cv::Mat texture(cv::Size size, int seed, double gain = 8) {
  cv::Mat n(size, CV_32FC3);
  cv::RNG rng(seed);
  rng.fill(n, cv::RNG::UNIFORM, 0, 1);
  cv::GaussianBlur(n, n, {0, 0}, 3.0);
  cv::Mat out;
  n.convertTo(out, CV_8UC3, 255 * gain, 255 * (0.5 - gain / 2));
  return out;
}

TEST(PaintAnimation, AVideosStrokesFollowItsMotionAndHoldWhereNothingMoves) {
  // The left half of the video is still; the right half's texture slides by
  // v a frame. The strokes ride the optical flow on the right and hold on the
  // left (where consecutive frames do not differ).
  const cv::Size size(320, 240);
  const cv::Point2d v(1.2, 0.5);
  const cv::Mat left = texture(size, 1), right = texture({size.width + 80, size.height + 60}, 2, 2);
  const int frames = 20;
  auto frame = [&](int t) {
    cv::Mat out = left.clone();
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, v.x * t, 0, 1, v.y * t);
    cv::Mat moved;
    cv::warpAffine(right, moved, shift, size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    moved.colRange(size.width / 2, size.width).copyTo(out.colRange(size.width / 2, size.width));
    return out;
  };
  const PaintConfig config =
      paint_config_from_json(nlohmann::json::parse(R"({"inkflow_paint": 1, "seed": 2, "cell": 4,
        "default": {"field": "gradient",
                    "strokes": {"spacing": 4, "width_min": 3, "width_max": 5,
                                "length_min": 6, "length_max": 12}}})"),
                             "test.json");
  PaintAnimator a(config, 2, false, size, "slide");
  const std::vector<cv::Mat> none(config.selectors.size());
  a.paint(frame(0), none);
  std::map<std::uint64_t, Vec2> start;
  for (const AnimatedStroke& s : a.animation().strokes()) start[s.id] = s.stroke.centre;
  for (int t = 1; t <= frames; ++t) a.paint(frame(t), none);
  double still = 0, along = 0, across = 0;
  int n_still = 0, n_moving = 0;
  const Vec2 dir{v.x / std::hypot(v.x, v.y), v.y / std::hypot(v.x, v.y)};
  for (const AnimatedStroke& s : a.animation().strokes()) {
    const auto it = start.find(s.id);
    if (it == start.end()) continue;
    const Vec2 p = it->second, d = s.stroke.centre - p;
    if (p.y < 30 || p.y > size.height - 30) continue;
    if (p.x < size.width / 2 - 30) still += norm(d), ++n_still;
    if (p.x > size.width / 2 + 30 && p.x < size.width - 30 - frames * v.x)
      along += dot(d, dir), across += std::abs(cross(dir, d)), ++n_moving;
  }
  ASSERT_GT(n_still, 100);
  ASSERT_GT(n_moving, 100);
  still /= n_still, along /= n_moving, across /= n_moving;
  const double truth = frames * std::hypot(v.x, v.y);
  std::printf(
      "%d frames, the right half sliding %.1f px: strokes there moved %.2f px along and %.2f "
      "across it (%d strokes); on the still left %.3f px (%d strokes)\n",
      frames, truth, along, across, n_moving, still, n_still);
  EXPECT_NEAR(along, truth, 0.1 * truth);
  EXPECT_LT(across, 0.1 * truth);
  EXPECT_LT(still, 0.5);
}

TEST(PaintAnimation, TheClipsFramesDifferByAtMostOneAndAHalfTimesTheVideos) {
  const std::string clip = kSamples + "/bunny_clip/big_buck_bunny_clip_640x360.mp4";
  const PaintConfig config = read_paint_config(kSamples + "/bunny_clip/paint.json");
  PaintFrames frames(clip, std::nullopt, std::nullopt);
  ASSERT_EQ(frames.count(), 240);
#if defined(__SANITIZE_ADDRESS__)
  // Under the sanitizers (7 times slower) the first 60 frames, held to the same bound.
  const int count = 60;
#else
  const int count = frames.count();
#endif
  PaintAnimator a(config, config.globals.seed, false, frames.size(), frames.identity());
  const std::vector<cv::Mat> none(config.selectors.size());
  cv::Mat prev_in, prev_out;
  double in = 0, out = 0;
  std::size_t fewest = 1u << 30, most = 0;
  for (int f = 0; f < count; ++f) {
    const cv::Mat image = frames.frame(f).clone();
    const cv::Mat painted = a.paint(image, none);
    if (f > 0) {
      in += mean_abs_diff(prev_in, image);
      out += mean_abs_diff(prev_out, painted);
      fewest = std::min(fewest, a.stroke_count()), most = std::max(most, a.stroke_count());
    }
    prev_in = image, prev_out = painted;
  }
  in /= count - 1, out /= count - 1;
  std::printf(
      "bunny clip, %d frames: consecutive painted frames differ by %.2f grey, the video's "
      "by %.2f (ratio %.2f); %zu..%zu strokes\n",
      count, out, in, out / in, fewest, most);
  EXPECT_LE(out, 1.5 * in);
  EXPECT_GT(out, 0.2 * in);  // it moves
}

}  // namespace
}  // namespace inkflow::pipeline
