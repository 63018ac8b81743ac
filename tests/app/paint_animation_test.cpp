// Painterly animation (issue 16) on the bundled samples: a film cut at a
// checkpoint paints the same frames as one run; a still's non-fluid regions
// hold still while its sky moves; on the bundled clip consecutive frames
// differ by at most 1.5x what the video's own frames do; a checkpoint from
// another config is refused, naming what differs.
#include "app/pipeline/paint_animation.h"

#include <gtest/gtest.h>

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
  // Away from the fluids: further than the widest fluid stroke's half width
  // plus the density control's reach (A_max's triangle side).
  cv::Mat inner;
  cv::erode(still, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {25, 25}));
  double still_mad = 0, inner_mad = 0, fluid_mad = 0;
  const int n = static_cast<int>(frames.size());
  for (int f = 1; f < n; ++f) {
    still_mad += mean_abs_diff(frames[f - 1], frames[f], still) / (n - 1);
    inner_mad += mean_abs_diff(frames[f - 1], frames[f], inner) / (n - 1);
    fluid_mad += mean_abs_diff(frames[f - 1], frames[f], still == 0) / (n - 1);
  }
  std::printf(
      "still animation, %d frames: consecutive frames differ by %.3f grey in the "
      "non-fluid regions (%.1f%% of the picture), %.3f grey 12 px inside them, %.2f grey "
      "in the fluid ones\n",
      n, still_mad, 100.0 * cv::countNonZero(still) / still.total(), inner_mad, fluid_mad);
  EXPECT_LE(inner_mad, 0.5);
  EXPECT_LE(still_mad, 0.5);
  EXPECT_GT(fluid_mad, 1.0);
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
