// Painterly stroke animation (issue 16): a 300-frame run of strokes carried
// by a shearing swirl keeps, after every frame, every Delaunay triangle of
// the live strokes within A_max, every pair at least d_min apart, and every
// stroke's alpha within 1/K of the last frame's; a stroke crossing into
// another region fades out while one with that region's values fades in;
// colours hold until the SSD threshold; fluid warping back-traces pixels.
#include "core/painterly/stroke_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/field/gradient_field.h"
#include "tests/core/painterly/delaunay_measure.h"

namespace inkflow {
namespace {

using testing::delaunay_measure;

/// A frame of two regions (left and right halves) of a smooth colour ramp.
StrokeFrame two_regions(cv::Size size) {
  StrokeFrame f;
  f.image = cv::Mat(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      f.image.at<cv::Vec3b>(y, x) = {static_cast<uchar>(60 + x / 4), 120,
                                     static_cast<uchar>(200 - y / 3)};
  f.labels = cv::Mat(size, CV_32S, cv::Scalar(0));
  f.labels(cv::Rect(size.width / 2, 0, size.width - size.width / 2, size.height)).setTo(1);
  f.cleaned = cv::Mat(size, CV_32F, cv::Scalar(0));
  for (int k = 0; k < 2; ++k) {
    f.fields.push_back(constant_field(size.width / 8, size.height / 8,
                                      {0, 0, size.width, size.height}, k ? 90.0 : 0.0));
    StrokeStyle st;
    st.spacing = 6;
    st.width_min = k ? 6 : 2, st.width_max = k ? 7 : 3;
    st.length_min = 10, st.length_max = 16;
    f.styles.push_back(st);
    f.recolour_ssd.push_back(0.01);
  }
  f.motion.resize(2);
  return f;
}

std::vector<BrushStroke> seed_strokes(const StrokeFrame& f) {
  std::vector<BrushStroke> out;
  for (int k = 0; k < 2; ++k) {
    auto s = place_strokes(f.image, f.labels, k, f.fields[k], f.cleaned, f.styles[k], 7);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

TEST(StrokeAnimation, ThreeHundredFramesKeepDensityAndFadeByOneKthAFrame) {
  const cv::Size size(320, 200);
  StrokeFrame f = two_regions(size);
  // A swirl round the centre plus a shear, the same in both regions: the
  // strokes bunch up, tear apart, leave the image and cross the halves.
  for (int k = 0; k < 2; ++k) {
    FlowGrid g(40, 25, {0, 0, size.width, size.height});
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec2 c = g.cell_centre(i, j), r = c - Vec2{160, 100};
        g.set(i, j, 0.02 * Vec2{-r.y, r.x} + Vec2{0.8 * std::sin(c.y / 30.0), 0});
      }
    f.motion[k].grid = g;
  }
  StrokeAnimationOptions o;
  o.density.max_area = 40;
  o.density.min_distance = 2;
  o.fade_frames = 8;
  StrokeAnimation anim(seed_strokes(f), o, 11);
  anim.settle(f);
  std::map<std::uint64_t, double> alpha;
  for (const AnimatedStroke& a : anim.strokes()) alpha[a.id] = a.stroke.alpha;
  double worst_area = 0, worst_gap = 1e9, worst_alpha = 0;
  long crossed = 0, removed = 0, inserted = 0;
  for (int frame = 1; frame <= 300; ++frame) {
    const StrokeFrameReport r = anim.step(f);
    crossed += r.crossed, removed += r.removed, inserted += r.inserted;
    std::map<std::uint64_t, double> now;
    for (const AnimatedStroke& a : anim.strokes()) {
      now[a.id] = a.stroke.alpha;
      const auto was = alpha.find(a.id);
      worst_alpha = std::max(worst_alpha,
                             std::abs(a.stroke.alpha - (was == alpha.end() ? 0.0 : was->second)));
    }
    for (const auto& [id, a] : alpha)  // gone: its alpha went to 0 this frame
      if (!now.count(id)) worst_alpha = std::max(worst_alpha, a);
    alpha = std::move(now);
    const auto [largest, closest] = delaunay_measure(anim.live_centres(), size);
    worst_area = std::max(worst_area, largest), worst_gap = std::min(worst_gap, closest);
  }
  std::printf(
      "stroke animation, 300 frames: %zu strokes at the end; %ld crossed, %ld removed, %ld "
      "inserted; largest triangle %.1f px^2 (A_max %.0f), closest pair %.2f px (d_min %.0f), "
      "largest alpha step %.4f (1/K %.4f)\n",
      anim.strokes().size(), crossed, removed, inserted, worst_area, o.density.max_area, worst_gap,
      o.density.min_distance, worst_alpha, 1.0 / o.fade_frames);
  EXPECT_LE(worst_area, o.density.max_area + 1e-6);
  EXPECT_GE(worst_gap, o.density.min_distance - 1e-6);
  EXPECT_LE(worst_alpha, 1.0 / o.fade_frames + 1e-9);
  EXPECT_GT(crossed, 50);
  EXPECT_GT(removed, 100);
  EXPECT_GT(inserted, 100);
}

TEST(StrokeAnimation, CrossingIntoAnotherRegionFadesOutAndInWithItsValues) {
  const cv::Size size(200, 100);
  StrokeFrame f = two_regions(size);
  BrushStroke s;
  s.centre = {98.5, 50};
  s.region = 0;
  s.width = 2.5, s.length = 12;
  s.spine = {{92.5, 50}, {104.5, 50}};
  s.colour = image_colour(f.image, s.centre);
  StrokeAnimationOptions o;
  o.fade_frames = 4;
  o.density.max_area = 1e9;  // no insertions: only the crossing
  StrokeAnimation anim({s}, o, 3);
  FlowGrid right(4, 4, {0, 0, size.width, size.height});
  for (std::size_t k = 0; k < right.size(); ++k) right.u[k] = 1.0f;
  f.motion[0].grid = right;
  // Region 1 moves too (a zero field): a region that does not move at all
  // (a still's unmoving one) gets no new strokes (checked below).
  f.motion[1].grid = FlowGrid(4, 4, {0, 0, size.width, size.height});
  const StrokeFrame into_moving = f;
  anim.step(f);  // 99.5: still region 0
  ASSERT_EQ(anim.strokes().size(), 1u);
  const StrokeFrameReport r = anim.step(f);  // 100.5: region 1
  EXPECT_EQ(r.crossed, 1);
  ASSERT_EQ(anim.strokes().size(), 2u);
  const AnimatedStroke& old_one = anim.strokes()[0];
  const AnimatedStroke& new_one = anim.strokes()[1];
  EXPECT_EQ(old_one.fade, -1);
  EXPECT_NEAR(old_one.stroke.alpha, 0.75, 1e-12);
  EXPECT_EQ(new_one.stroke.region, 1);
  EXPECT_NEAR(new_one.stroke.alpha, 0.25, 1e-12);
  EXPECT_GE(new_one.stroke.width, 6.0);  // region 1's widths
  // The vertical field of region 1: its spine runs up and down.
  ASSERT_GE(new_one.stroke.spine.size(), 2u);
  const Vec2 d = new_one.stroke.spine.back() - new_one.stroke.spine.front();
  EXPECT_LT(std::abs(d.x), 0.1 * std::abs(d.y));

  // Into a region that does not move (a still's unmoving region, with
  // still_clip): the stroke fades out and nothing is born there.
  StrokeFrame into_still = into_moving;
  into_still.motion[1] = RegionMotion();
  StrokeAnimation held({s}, o, 3);
  held.step(into_still);
  const StrokeFrameReport r2 = held.step(into_still);
  EXPECT_EQ(r2.crossed, 1);
  ASSERT_EQ(held.strokes().size(), 1u);
  EXPECT_EQ(held.strokes()[0].fade, -1);
  EXPECT_EQ(held.strokes()[0].stroke.region, 0);
}

TEST(StrokeAnimation, ColoursHoldUntilTheirRegionsThreshold) {
  const cv::Size size(200, 100);
  StrokeFrame f = two_regions(size);
  StrokeAnimationOptions o;
  o.density.max_area = 1e9, o.density.min_distance = 0;
  StrokeAnimation anim(seed_strokes(f), o, 5);
  const std::vector<AnimatedStroke> before = anim.strokes();
  // A small change (3 grey a channel: SSD 4e-4) keeps every colour...
  StrokeFrame g = f;
  g.image = cv::Mat();
  cv::add(f.image, cv::Scalar::all(3), g.image);
  EXPECT_EQ(anim.step(g).recoloured, 0);
  // ...a large one in the left half only (40 grey: SSD 0.074) recolours it.
  g.image = f.image.clone();
  g.image(cv::Rect(0, 0, 100, 100)) += cv::Scalar(40, 40, 40);
  const StrokeFrameReport r = anim.step(g);
  int left = 0, inner = 0;  // inner: clear of the edge bilinear sampling blurs
  for (const AnimatedStroke& a : before) {
    left += a.stroke.region == 0;
    inner += a.stroke.region == 0 && a.stroke.centre.x < 99;
  }
  EXPECT_GE(r.recoloured, inner);
  EXPECT_LE(r.recoloured, left);
  for (std::size_t k = 0; k < before.size(); ++k) {
    const AnimatedStroke& a = anim.strokes()[k];
    ASSERT_EQ(a.id, before[k].id);
    EXPECT_EQ(a.stroke.d_colour, before[k].stroke.d_colour);  // the deltas stay
    if (a.stroke.region == 0 && a.stroke.centre.x < 99) {
      EXPECT_NEAR(a.base[0], before[k].base[0] + 40 / 255.0, 2.5e-3);
    } else if (a.stroke.region == 1) {
      EXPECT_EQ(a.stroke.colour, before[k].stroke.colour);
    }
  }
}

TEST(StrokeAnimation, WarpingBackTracesEveryPixel) {
  cv::Mat img(80, 120, CV_32F);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<float>(y, x) = static_cast<float>(100 + 40 * std::sin(x / 7.0) * std::cos(y / 9.0));
  const cv::Mat flow(img.size(), CV_32FC2, cv::Scalar(2.5, -1.25));
  const cv::Mat w = warp_along_flow(img, flow);
  double err = 0, wrong = 0;
  int n = 0;
  for (int y = 10; y < 70; ++y)
    for (int x = 10; x < 110; ++x) {
      const double want = 100 + 40 * std::sin((x - 2.5) / 7.0) * std::cos((y + 1.25) / 9.0);
      const double forward = 100 + 40 * std::sin((x + 2.5) / 7.0) * std::cos((y - 1.25) / 9.0);
      err += std::abs(w.at<float>(y, x) - want), ++n;
      wrong += std::abs(w.at<float>(y, x) - forward);
    }
  EXPECT_LT(err / n, 0.1);    // bilinear on a smooth image: pixel x takes image(x - flow)
  EXPECT_GT(wrong / n, 5.0);  // not image(x + flow)
}

TEST(StrokeAnimation, RelaxedSpinesEaseTowardsTheTracedOne) {
  const Polyline a{{0, 0}, {10, 0}}, b{{0, 4}, {5, 4}, {10, 4}};
  const Polyline half = relax_spine(a, b, 0.5);
  ASSERT_EQ(half.size(), 3u);
  for (const Vec2& p : half) EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(half[1].x, 5.0, 1e-12);
  EXPECT_EQ(relax_spine(a, b, 1.0), b);
  // Reversed: the nearer ends pair, so the stroke does not turn over.
  const Polyline r = relax_spine(a, Polyline(b.rbegin(), b.rend()), 0.5);
  EXPECT_NEAR(r.front().x, 0.0, 1e-12);
}

}  // namespace
}  // namespace inkflow
