// Ink fading (TVCG 2016 Sec. 5.5): the alpha map, segment splits at the
// oscillation's peaks and valleys, and no popping.
#include "core/animation/ink_fading.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inkflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

SkeletalStroke wavy(double length, double waves, double amp) {
  SkeletalStroke s;
  for (double x = 0; x <= length; x += 2.0)
    s.skeleton.push_back({100 + x, 200 + amp * std::sin(2 * kPi * waves * x / length)});
  s.length = polyline_length(s.skeleton);
  s.flow_path.degree = 1;
  s.flow_path.knots = {0, 0, 1, 1};
  s.flow_path.control_points = {{100, 200}, {100 + length, 200}};
  return s;
}

TEST(InkFading, AlphaMapRisesAndFalls) {
  const auto& m = ink_alpha_map();
  ASSERT_EQ(m.size(), 176u);
  EXPECT_DOUBLE_EQ(m.front(), 10.0 / 180);
  EXPECT_DOUBLE_EQ(m[85], 1.0);
  EXPECT_DOUBLE_EQ(m.back(), 0.0);
  for (std::size_t k = 1; k < m.size(); ++k)
    EXPECT_LE(std::abs(m[k] - m[k - 1]), 2.0 / 180 + 1e-12);
  EXPECT_EQ(fade_alpha(-1, 100), 0.0);
  EXPECT_EQ(fade_alpha(100, 100), 0.0);
  EXPECT_NEAR(fade_alpha(100.0 * 85 / 175, 100), 1.0, 1e-9);  // the peak, entry 85 of 0..175
}

TEST(InkFading, LongStrokesSplitAtPeaksAndValleysAndFadeLonger) {
  const SkeletalStroke s = wavy(300, 3, 6);
  const auto splits = fading_splits(s);
  // 3 waves: 6 extrema, at 25, 75, ... px; all but those too near the ends.
  EXPECT_GE(splits.size(), 6u);
  EXPECT_LE(splits.size(), 8u);
  EXPECT_NEAR(splits[1], 25.0, 3.0);
  EXPECT_GT(fade_period(300), fade_period(40));
  EXPECT_EQ(fading_splits(wavy(40, 1, 2)).size(), 2u);  // a short stroke fades as one segment
}

TEST(InkFading, NoPoppingOverTheWholeCycle) {
  for (const SkeletalStroke& s : {wavy(300, 3, 6), wavy(60, 1, 2), wavy(500, 2, 8)}) {
    const double cycle = fade_cycle(s);
    std::vector<double> prev = stroke_alpha(s, -1.0);
    for (double a : prev) EXPECT_EQ(a, 0.0);
    double peak = 0;
    for (double t = 0; t <= cycle + 2; t += 1.0) {
      const auto cur = stroke_alpha(s, t);
      for (std::size_t k = 0; k < cur.size(); ++k) {
        EXPECT_LE(std::abs(cur[k] - prev[k]), 0.1) << "frame " << t << " point " << k;
        peak = std::max(peak, cur[k]);
      }
      prev = cur;
    }
    EXPECT_GT(peak, 0.95);
    for (double a : prev) EXPECT_EQ(a, 0.0);  // gone at the end of the cycle
  }
}

}  // namespace
}  // namespace inkflow
