// Cutting a trace where a second stroke laid tip to tip begins (issue 11 item 8).
#include "stroke_extraction/stroke_splitting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <opencv2/imgproc.hpp>

#include "core/random_stream.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow {
namespace {

/// A straight profile of n samples 2 px apart with width and ink per sample.
StrokeProfile make_profile(int n, const std::function<double(int)>& width,
                           const std::function<double(int)>& ink) {
  StrokeProfile p;
  for (int i = 0; i < n; ++i) {
    p.centre.push_back({10.0 + 2.0 * i, 50.0});
    p.width.push_back(width(i));
    p.ink.push_back(ink(i));
  }
  p.dry_brush_ratio = 0.1;
  return p;
}

TEST(SplitAtSteps, TwoStrokesTipToTipAreCutWhereTheSecondBegins) {
  // 40 samples of a thin pale line, then 40 of a broader darker one.
  const StrokeProfile p = make_profile(
      80, [](int i) { return i < 40 ? 2.4 : 4.0; }, [](int i) { return i < 40 ? 0.28 : 0.44; });
  const auto pieces = split_at_steps(p, 2.0);
  ASSERT_EQ(pieces.size(), 2u);
  // The cut lies at the step (the first piece ends within 2 samples of it),
  // and the pieces share the cut sample and keep their own values.
  EXPECT_NEAR(static_cast<double>(pieces[0].centre.size()), 41.0, 2.0);
  EXPECT_EQ(pieces[0].centre.size() + pieces[1].centre.size(), 81u);
  EXPECT_EQ(pieces[0].centre.back().x, pieces[1].centre.front().x);
  EXPECT_DOUBLE_EQ(pieces[0].ink.front(), 0.28);
  EXPECT_DOUBLE_EQ(pieces[1].ink.back(), 0.44);
  EXPECT_DOUBLE_EQ(pieces[1].dry_brush_ratio, 0.1);
  // Width alone steps too (ink equal): still two.
  const StrokeProfile w = make_profile(
      80, [](int i) { return i < 40 ? 2.2 : 4.4; }, [](int) { return 0.4; });
  EXPECT_EQ(split_at_steps(w, 2.0).size(), 2u);
  // Ratios of 1 never cut.
  StrokeSplitOptions off;
  off.ink_ratio = off.width_ratio = 1;
  EXPECT_EQ(split_at_steps(p, 2.0, off).size(), 1u);
}

TEST(SplitAtSteps, OneBrushStrokeStaysWhole) {
  // A drying brush: ink falls 0.5 -> 0.2 along 160 px, tapered tips.
  const auto taper = [](int i, int n) {
    const double t = std::min(i, n - 1 - i);
    return std::min(3.0, 0.6 + 0.5 * t);
  };
  const StrokeProfile dry = make_profile(
      80, [&](int i) { return taper(i, 80); }, [](int i) { return 0.5 - 0.3 * i / 79.0; });
  EXPECT_EQ(split_at_steps(dry, 2.0).size(), 1u);
  // Dry-brush flicker: ink jumps between 0.2 and 0.5 sample to sample (no
  // steady level on either side).
  RandomStream rng(7);
  std::vector<double> flicker(80);
  for (double& v : flicker) v = rng.uniform() < 0.5 ? 0.2 : 0.5;
  const StrokeProfile fl = make_profile(
      80, [](int) { return 3.0; }, [&](int i) { return flicker[i]; });
  EXPECT_EQ(split_at_steps(fl, 2.0).size(), 1u);
  // A step too close to an end (a tip) leaves no piece long enough.
  const StrokeProfile tip = make_profile(
      40, [](int i) { return i < 8 ? 1.5 : 3.5; }, [](int i) { return i < 8 ? 0.2 : 0.45; });
  EXPECT_EQ(split_at_steps(tip, 2.0).size(), 1u);
}

TEST(ExtractStrokes, TwoLinesLaidTipToTipAreTwoStrokes) {
  // A pale thin line whose tail lies under the head of a darker, broader one:
  // one unbroken skeleton.
  cv::Mat img(120, 420, CV_8UC3, cv::Scalar(225, 232, 236));
  cv::line(img, {40, 60}, {214, 60}, cv::Scalar(150, 158, 162), 3, cv::LINE_AA);
  cv::line(img, {206, 60}, {380, 60}, cv::Scalar(105, 112, 116), 5, cv::LINE_AA);
  const auto along_x = [](const SkeletalStroke& s) {
    double lo = 1e9, hi = -1e9;
    for (const Vec2& p : s.skeleton) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    return std::pair<double, double>{lo, hi};
  };
  const StrokeSet set = extract_strokes(img, {}, {});
  ASSERT_EQ(set.strokes.size(), 2u);
  auto a = along_x(set.strokes[0]), b = along_x(set.strokes[1]);
  if (a.first > b.first) std::swap(a, b);
  // Each stroke covers its own line and ends near where the other begins.
  EXPECT_LE(a.first, 46);
  EXPECT_NEAR(a.second, 210, 10);
  EXPECT_NEAR(b.first, 210, 10);
  EXPECT_GE(b.second, 374);
  // Without the cut the tracer follows both as one.
  ExtractOptions o;
  o.split.ink_ratio = o.split.width_ratio = 1;
  EXPECT_EQ(extract_strokes(img, {}, o).strokes.size(), 1u);
}

}  // namespace
}  // namespace inkflow
