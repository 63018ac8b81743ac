// The moving painting as a viewer sees it (issue 4, "Measured"): frames from
// the whole pipeline of `inkflow animate` on a synthetic painting written as a
// project — extraction, field, groups, timeline, inpainted background, the
// shared GL stroke renderer, the outside-region copy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "core/image_io.h"
#include "core/project.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/water_strokes.h"
#include "tests/core/animation/pop_check.h"
#include "tests/fixtures/synthetic_project.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

struct Movie {
  SynthPainting painting;
  std::unique_ptr<pipeline::AnimationScene> scene;
};

/// A synthetic painting and its project file in a temporary folder, prepared
/// as `inkflow animate` prepares it.
Movie make_movie(std::uint64_t seed, int loop_frames, bool dense_aged = false) {
  Movie m;
  SynthOptions o = dense_aged ? SynthOptions::dense_aged(seed) : SynthOptions();
  o.seed = seed;
  o.strokes = 60;
  const test::SyntheticProject sp =
      test::write_synthetic_project(o, "inkflow_animate_" + std::to_string(seed));
  m.painting = sp.painting;
  NullProgress np;
  m.scene = pipeline::prepare_animation(sp.project, sp.file, loop_frames, 1u, np);
  return m;
}

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

/// Ink in the flow region: how far the frame is below the background, summed.
double ink(const cv::Mat& frame, const cv::Mat& background, const cv::Mat& region) {
  cv::Mat f, b, d;
  grey(frame).convertTo(f, CV_32F);
  grey(background).convertTo(b, CV_32F);
  d = cv::max(b - f, 0.0);
  d.setTo(0, region == 0);
  return cv::sum(d)[0] / 255;
}

double mad(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat d;
  cv::absdiff(grey(a), grey(b), d);
  return cv::mean(d, mask)[0];
}

TEST(Animate, FrameZeroIsThePaintingAndInkMovesWithTheField) {
  const Movie m = make_movie(41, 0);
  const auto& sc = *m.scene;
  pipeline::FrameRenderer r(sc, sc.painting.cols, sc.painting.rows);
  const double mad0 = mad(r.render(0), sc.painting, sc.region);
  // Dense optical flow between consecutive frames where ink moves.
  double angle = 0;
  int n = 0;
  for (int t = 30; t < 400; t += 20) {
    const cv::Mat a = grey(r.render(t)), b = grey(r.render(t + 1));
    cv::Mat flow, diff;
    cv::calcOpticalFlowFarneback(a, b, flow, 0.5, 3, 15, 3, 5, 1.2, 0);
    cv::absdiff(a, b, diff);
    for (int y = 0; y < a.rows; y += 2)
      for (int x = 0; x < a.cols; x += 2) {
        if (diff.at<uchar>(y, x) < 3 || sc.region.at<uchar>(y, x) == 0) continue;
        const cv::Point2f f = flow.at<cv::Point2f>(y, x);
        if (std::hypot(f.x, f.y) < 0.2) continue;
        const Vec2 u = sc.field.field.sample({x + 0.5, y + 0.5});
        if (norm(u) < 1e-3) continue;
        angle += angle_between_deg({f.x, f.y}, u);
        ++n;
      }
  }
  std::printf("frame 0 MAD %.2f grey levels; optical flow vs field %.1f deg over %d samples\n",
              mad0, angle / std::max(1, n), n);
  EXPECT_LE(mad0, 4.0);
  test::expect_no_pops(*sc.timeline, 900);  // every instance of the real pipeline's timeline
  ASSERT_GT(n, 500);
  EXPECT_LE(angle / n, 25.0);
}

/// Seed 41 clean, seed 72 dense and aged.
class AnimateDensity : public ::testing::TestWithParam<std::pair<int, bool>> {};

TEST_P(AnimateDensity, HoldsNoInkInObstaclesAndNothingChangesOutside) {
  const Movie m = make_movie(GetParam().first, 0, GetParam().second);
  const auto& sc = *m.scene;
  pipeline::FrameRenderer r(sc, sc.painting.cols, sc.painting.rows);
  const cv::Mat f0 = r.render(0);
  const double ink0 = ink(f0, sc.background, sc.region);
  cv::Mat obstacles = sc.obstacles & sc.region;
  const cv::Mat outside = sc.region == 0;
  double lo = 1e30, hi = 0, sum = 0;
  int samples = 0, obstacle_pixels = 0, outside_pixels = 0;
  // 60 s at 30 fps, every 5th frame.
  for (int t = 0; t < 1800; t += 5) {
    const cv::Mat f = r.render(t);
    const double c = ink(f, sc.background, sc.region) / ink0;
    if (c < 0.85) std::printf("frame %d coverage %.3f\n", t, c);
    lo = std::min(lo, c), hi = std::max(hi, c), sum += c, ++samples;
    cv::Mat d;
    cv::absdiff(grey(f), grey(f0), d);
    obstacle_pixels += cv::countNonZero((d > 2) & obstacles);
    outside_pixels += cv::countNonZero((d > 0) & outside);
  }
  std::printf(
      "ink coverage over 60 s relative to the painting: min %.3f max %.3f mean %.3f "
      "(%d frames); obstacle pixels changed %d; outside pixels changed %d\n",
      lo, hi, sum / samples, samples, obstacle_pixels, outside_pixels);
  EXPECT_GE(lo, 0.8);
  EXPECT_LE(hi, 1.2);
  EXPECT_EQ(obstacle_pixels, 0);
  EXPECT_EQ(outside_pixels, 0);
  ASSERT_GT(cv::countNonZero(obstacles), 1000);  // the painting has rocks in its water
}

INSTANTIATE_TEST_SUITE_P(Seeds, AnimateDensity,
                         ::testing::Values(std::make_pair(41, false), std::make_pair(72, true)));

TEST(Animate, LoopLeadsBackIntoTheFirstFrame) {
  const int loop = 300;
  const Movie m = make_movie(41, loop);
  const auto& sc = *m.scene;
  pipeline::FrameRenderer r(sc, sc.painting.cols, sc.painting.rows);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < loop; ++t) frames.push_back(r.render(t));
  double worst = 0;
  for (int t = 1; t < loop; ++t) worst = std::max(worst, mad(frames[t - 1], frames[t], sc.region));
  const double jump = mad(frames[loop - 1], frames[0], sc.region);
  const double again = mad(r.render(loop), frames[0], sc.region);
  std::printf(
      "loop of %d frames: last -> first %.3f grey levels; largest neighbour step %.3f; "
      "frame %d vs frame 0 %.3f; frame 0 vs painting %.2f\n",
      loop, jump, worst, loop, again, mad(frames[0], sc.painting, sc.region));
  // A frozen animation would pass the two checks above: the water must move.
  const double mid = mad(frames[loop / 2], frames[0], sc.region);
  std::printf("loop: frame %d vs frame 0 %.3f grey levels\n", loop / 2, mid);
  EXPECT_GT(mid, 0.1);
  EXPECT_GT(worst, 0.01);
  EXPECT_LE(jump, worst + 1e-9);
  EXPECT_LE(again, 0.01);
  EXPECT_LE(mad(frames[0], sc.painting, sc.region), 4.0);
}

// init and extract say why the other strokes stay still: on the CLI test's
// synthetic painting (seed 3, 12 strokes) every still stroke gives one
// reason, counted once, most first; past `most` reasons the rest are "other".
TEST(StillReasons, EachReasonCountedMostFirst) {
  const SynthPainting sp =
      generate_synthetic_painting({.width = 320, .height = 240, .seed = 3, .strokes = 12});
  const cv::Mat region(sp.image.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(sp.image, {}, {});
  const WaterIdentification id =
      identify_water_strokes(sp.image, region, set, sp.truth.flow.direction, false);
  const auto reasons = pipeline::still_reasons(id);
  ASSERT_GE(reasons.size(), 2u);
  int still = 0;
  for (std::size_t k = 0; k < reasons.size(); ++k) {
    still += reasons[k].second;
    if (k > 0) {
      EXPECT_GE(reasons[k - 1].second, reasons[k].second);
    }
  }
  EXPECT_EQ(still, static_cast<int>(set.strokes.size()) - id.water_strokes);
  EXPECT_EQ(pipeline::still_reasons_line(reasons).rfind(
                "still: " + std::to_string(reasons[0].second) + " " + reasons[0].first, 0),
            0u);
  EXPECT_EQ(pipeline::still_reasons_line({}), "");
  const std::vector<std::pair<std::string, int>> many = {
      {"off the water", 9},  {"short", 5},      {"curled", 3},
      {"isolated", 2},       {"in clutter", 2}, {"a shore (land on one side)", 1},
      {"across the flow", 1}};
  EXPECT_EQ(pipeline::still_reasons_line(many, 3),
            "still: 9 off the water, 5 short, 3 curled, 6 other");
}

}  // namespace
}  // namespace inkflow
