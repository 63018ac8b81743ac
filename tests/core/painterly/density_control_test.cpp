// Density control (issue 16): after every frame of a 300-frame run of
// strokes carried by a shearing swirl, no Delaunay triangle (centres plus
// the image corners) is larger than A_max and no two strokes are closer than
// d_min; the younger (or the lower) of a close pair goes.
#include "core/painterly/density_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/painterly/brush_strokes.h"
#include "tests/core/painterly/delaunay_measure.h"

namespace inkflow {
namespace {

using testing::delaunay_measure;

TEST(DensityControl, ThreeHundredFramesKeepEveryTriangleSmallAndEveryPairApart) {
  const cv::Size size(640, 360);
  DensityOptions o;  // A_max 40 px^2, d_min 2 px
  std::vector<Vec2> pts;
  std::vector<double> ages;
  for (const Vec2& h : halton_points(2500))
    pts.push_back({h.x * 640, h.y * 360}), ages.push_back(0);
  double worst_area = 0, worst_gap = 1e9;
  long inserted = 0, removed = 0;
  for (int frame = 0; frame < 300; ++frame) {
    // A swirl round the centre plus a shear: strokes bunch up and tear apart.
    for (auto& p : pts) {
      const Vec2 r = p - Vec2{320, 180};
      p = p + 0.01 * Vec2{-r.y, r.x} + Vec2{0.8 * std::sin(p.y / 40.0), 0};
      // Strokes leaving the picture come back at the other side (clamping
      // would line them up on the border, where a Delaunay triangulation is
      // not unique and two implementations may disagree).
      p.x = std::fmod(p.x + 640.0, 640.0), p.y = std::fmod(p.y + 360.0, 360.0);
    }
    for (auto& a : ages) a += 1;
    const DensityEdit e = density_control(pts, ages, size, o);
    std::vector<Vec2> next;
    std::vector<double> next_ages;
    std::vector<char> gone(pts.size(), 0);
    for (int k : e.removed) gone[k] = 1;
    for (std::size_t k = 0; k < pts.size(); ++k)
      if (!gone[k]) next.push_back(pts[k]), next_ages.push_back(ages[k]);
    for (const Vec2& p : e.inserted) next.push_back(p), next_ages.push_back(0);
    inserted += static_cast<long>(e.inserted.size());
    removed += static_cast<long>(e.removed.size());
    pts = std::move(next), ages = std::move(next_ages);
    const auto [largest, closest] = delaunay_measure(pts, size);
    worst_area = std::max(worst_area, largest), worst_gap = std::min(worst_gap, closest);
  }
  std::printf(
      "density control, 300 frames: %zu strokes at the end; %ld inserted, %ld removed; largest "
      "triangle %.1f px^2 (A_max %.0f), closest pair %.2f px (d_min %.0f)\n",
      pts.size(), inserted, removed, worst_area, o.max_area, worst_gap, o.min_distance);
  EXPECT_LE(worst_area, o.max_area + 1e-6);
  EXPECT_GE(worst_gap, o.min_distance - 1e-6);
  EXPECT_GT(inserted, 100);
  EXPECT_GT(removed, 100);
}

TEST(DensityControl, TheYoungerOrTheLowerGoes) {
  const std::vector<Vec2> pts{{100, 100}, {101, 100}};
  DensityOptions o;
  o.max_area = 1e9;  // no insertions
  EXPECT_EQ(density_control(pts, {5, 1}, {200, 200}, o).removed, std::vector<int>{1});
  EXPECT_EQ(density_control(pts, {1, 5}, {200, 200}, o).removed, std::vector<int>{0});
  o.remove = "lower";
  EXPECT_EQ(density_control(pts, {1, 5}, {200, 200}, o).removed, std::vector<int>{0});
  EXPECT_EQ(density_control(pts, {5, 1}, {200, 200}, o).removed, std::vector<int>{0});
}

}  // namespace
}  // namespace inkflow
