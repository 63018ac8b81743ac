// Painterly strokes (issue 15): the Halton centres; curved strokes follow
// their field (mean angle between spine and field <= 5 deg); with clipping on
// at most 2 % of a region's stroke pixels fall in another region; the
// strokes cover the region; the same seed places the same strokes.
#include "core/painterly/brush_strokes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/field/flow_grid.h"
#include "core/painterly/cleaned_sobel.h"

namespace inkflow {
namespace {

/// A swirl round (200, 150) on 4-px cells over a 400 x 300 image.
FlowGrid swirl() {
  FlowGrid f(100, 75, {0, 0, 400, 300});
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 r = f.cell_centre(i, j) - Vec2{200, 150};
      f.set(i, j, norm(r) > 1e-6 ? normalized(perp(r)) : Vec2{1, 0});
    }
  return f;
}

/// Rasterises the strokes' strips: CV_8UC1 count of strokes per pixel (saturating).
cv::Mat coverage(const std::vector<BrushStroke>& strokes, cv::Size size) {
  cv::Mat c = cv::Mat::zeros(size, CV_8U), one = cv::Mat::zeros(size, CV_8U);
  const cv::Rect whole({0, 0}, size);
  for (const auto& s : strokes) {
    const std::vector<Vec2> st = stroke_strip(s);
    std::vector<cv::Point> corners;
    for (const Vec2& p : st) corners.emplace_back(cvRound(p.x * 4), cvRound(p.y * 4));
    if (corners.empty()) continue;
    // One stroke's own pixels, counted once however its quads overlap.
    const cv::Rect box = cv::boundingRect(corners) & whole;
    for (std::size_t k = 0; k + 3 < corners.size(); k += 2)  // (L_k, R_k, R_k+1, L_k+1)
      cv::fillConvexPoly(
          one, std::vector<cv::Point>{corners[k], corners[k + 1], corners[k + 3], corners[k + 2]},
          cv::Scalar(1), cv::LINE_8);
    if (box.empty()) continue;
    c(box) += one(box);
    one(box).setTo(0);
  }
  return c;
}

TEST(Halton, BasesTwoAndThree) {
  const auto h = halton_points(3);
  EXPECT_DOUBLE_EQ(h[0].x, 0.5);
  EXPECT_NEAR(h[0].y, 1.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(h[1].x, 0.25);
  EXPECT_NEAR(h[1].y, 2.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(h[2].x, 0.75);
  EXPECT_NEAR(h[2].y, 1.0 / 9, 1e-12);
  const auto s = halton_points(3, {0.75, 0.0});
  EXPECT_DOUBLE_EQ(s[0].x, 0.25);
}

TEST(BrushStrokes, CurvedStrokesFollowTheirField) {
  const cv::Mat image(300, 400, CV_8UC3, cv::Scalar(120, 140, 160));
  const cv::Mat labels = cv::Mat::zeros(300, 400, CV_32S);
  const cv::Mat cleaned = cleaned_sobel(image);
  const FlowGrid f = swirl();
  StrokeStyle st;
  st.length_min = 30, st.length_max = 60;
  const std::vector<BrushStroke> strokes = place_strokes(image, labels, 0, f, cleaned, st, 5);
  double sum = 0;
  int n = 0;
  for (const auto& s : strokes)
    for (std::size_t k = 0; k + 1 < s.spine.size(); ++k) {
      const Vec2 mid = 0.5 * (s.spine[k] + s.spine[k + 1]);
      if (distance(mid, {200, 150}) < 12) continue;  // the swirl's own centre
      const Vec2 t = s.spine[k + 1] - s.spine[k], u = f.sample(mid);
      sum += std::min(angle_between_deg(t, u), angle_between_deg(t, u * -1.0));
      ++n;
    }
  std::printf("%zu curved strokes: spine against field %.2f deg on average over %d segments\n",
              strokes.size(), sum / n, n);
  ASSERT_GT(strokes.size(), 3000u);  // 400 x 300 at 5 px spacing
  EXPECT_LE(sum / n, 5.0);
  // Deterministic for a seed, different for another.
  const auto again = place_strokes(image, labels, 0, f, cleaned, st, 5);
  const auto other = place_strokes(image, labels, 0, f, cleaned, st, 6);
  ASSERT_EQ(again.size(), strokes.size());
  EXPECT_EQ(again[10].centre.x, strokes[10].centre.x);
  EXPECT_EQ(again[10].width, strokes[10].width);
  EXPECT_NE(other[10].centre.x, strokes[10].centre.x);
}

TEST(BrushStrokes, ClippedStrokesStayInTheirRegionAndCoverIt) {
  // Two regions split by a wavy colour edge; the field runs straight across it.
  cv::Mat image(300, 400, CV_8UC3), labels(300, 400, CV_32S);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) {
      const bool right = x > 200 + 30 * std::sin(y / 40.0);
      image.at<cv::Vec3b>(y, x) = right ? cv::Vec3b(200, 80, 40) : cv::Vec3b(40, 160, 230);
      labels.at<int>(y, x) = right ? 1 : 0;
    }
  const cv::Mat cleaned = cleaned_sobel(image);
  FlowGrid f(100, 75, {0, 0, 400, 300});
  for (std::size_t k = 0; k < f.size(); ++k) f.u[k] = 1, f.v[k] = 0.2f;
  StrokeStyle st;
  std::vector<BrushStroke> all;
  for (int r : {0, 1}) {
    auto s = place_strokes(image, labels, r, f, cleaned, st, 9);
    all.insert(all.end(), s.begin(), s.end());
  }
  // Stroke pixels (at 4x supersampling) in the other region.
  long in = 0, out = 0;
  for (int r : {0, 1}) {
    std::vector<BrushStroke> mine;
    for (const auto& s : all)
      if (s.region == r) mine.push_back(s);
    const cv::Mat c = coverage(mine, {1600, 1200});
    cv::Mat lab;
    cv::resize(labels, lab, {1600, 1200}, 0, 0, cv::INTER_NEAREST);
    in += cv::countNonZero(c > 0);
    out += cv::countNonZero((c > 0) & (lab != r));
  }
  const cv::Mat c = coverage(all, {1600, 1200});
  const double covered = cv::countNonZero(c > 0) / (1600.0 * 1200.0);
  std::printf("clipped strokes: %zu; %.2f %% of their pixels in the other region; cover %.1f %%\n",
              all.size(), 100.0 * out / in, 100 * covered);
  EXPECT_LE(static_cast<double>(out) / in, 0.02);
  EXPECT_GE(covered, 0.97);
}

}  // namespace
}  // namespace inkflow
