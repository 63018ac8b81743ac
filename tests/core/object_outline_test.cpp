// Object geometry of the 2.5D scene (Sec. 4.1), GL-free in core: Intelligent
// Scissors snap scribbled points to the object's edge; heights meet their
// scribbles and the outline stays at 0; polygons fill as masks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/idw_heights.h"
#include "core/polygon_mask.h"
#include "core/regions.h"
#include "core/scissors_outline.h"
#include "tests/fixtures/rock_painting.h"

namespace inkflow {
namespace {

using test::rock_painting;

/// Distance from p to the ellipse (200, 150), semi-axes 100, 70 (sampled).
double to_ellipse(const Vec2& p) {
  double best = 1e30;
  for (int k = 0; k < 2000; ++k) {
    const double a = 2 * M_PI * k / 2000;
    best = std::min(best, distance(p, {200 + 100 * std::cos(a), 150 + 70 * std::sin(a)}));
  }
  return best;
}

TEST(ScissorsOutline, SnapsToTheEdge) {
  const cv::Mat img = rock_painting();
  Polyline clicks;  // 8 points 12 px outside the rock's edge
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * M_PI * k / 8;
    clicks.push_back({200 + 112 * std::cos(a), 150 + 82 * std::sin(a)});
  }
  const Polyline outline = scissors_outline(img, clicks, 1.0, "rock");
  double mean = 0, clicked = 0;
  for (const Vec2& p : outline) mean += to_ellipse(p);
  for (const Vec2& p : clicks) clicked += to_ellipse(p);
  mean /= outline.size(), clicked /= clicks.size();
  std::printf("scissors outline: %zu points, mean distance to the edge %.2f px (clicks %.2f px)\n",
              outline.size(), mean, clicked);
  EXPECT_LT(mean, 2.5);
  EXPECT_GT(clicked, 10.0);
  EXPECT_FALSE(polygon_self_intersects(outline));
  EXPECT_THROW(scissors_outline(img, {{10, 10}, {500, 10}, {10, 200}}, 1.0, "rock"), InputError);
}

TEST(IdwHeights, MeetTheirScribblesAndTheOutlineStaysAtZero) {
  const Polyline outline = {{100, 100}, {300, 100}, {300, 200}, {100, 200}};
  const std::vector<HeightScribble> scribbles = {{{{180, 150}, {220, 150}}, 40.0}};
  std::vector<Vec2> at = {{180, 150}, {200, 150}, {100, 100}, {300, 150}, {150, 150}, {200, 110}};
  const auto h = idw_heights(at, outline, scribbles, 2.0);
  EXPECT_NEAR(h[0], 40.0, 1e-9);  // on the scribble
  EXPECT_NEAR(h[1], 40.0, 1e-9);
  EXPECT_NEAR(h[2], 0.0, 1e-9);  // on the outline
  EXPECT_NEAR(h[3], 0.0, 1e-9);
  EXPECT_GT(h[4], 0.0);  // between: inside (0, 40)
  EXPECT_LT(h[4], 40.0);
  EXPECT_LT(h[5], h[4]);  // nearer the outline, lower
  EXPECT_EQ(idw_heights(at, outline, {}, 2.0), std::vector<double>(at.size(), 0.0));
}

TEST(PolygonMask, FillsTheInsideWithItsBoundary) {
  const Polyline square = {{10, 10}, {29, 10}, {29, 19}, {10, 19}};
  const cv::Mat m = polygon_mask(square, {40, 30});
  EXPECT_EQ(cv::countNonZero(m), 20 * 10);
  EXPECT_EQ(m.at<uchar>(10, 10), 255);
  EXPECT_EQ(m.at<uchar>(9, 10), 0);
  // Fewer than 3 points have no inside; an offset shifts after rounding.
  EXPECT_EQ(cv::countNonZero(polygon_mask({{1, 1}, {20, 20}}, {40, 30})), 0);
  cv::Mat shifted = cv::Mat::zeros(30, 40, CV_8U);
  fill_polygon(shifted, square, 255, {-5, -5});
  EXPECT_EQ(shifted.at<uchar>(5, 5), 255);
  EXPECT_EQ(shifted.at<uchar>(15, 25), 0);
  EXPECT_EQ(cv::countNonZero(polygons_mask({square, square}, {40, 30})), 200);
}

TEST(Regions, ValidateNamesTheInputAndMaskCoversRectsAndPolygons) {
  FlowRegions r;
  r.rects = {{0, 0, 10, 10}};
  r.polygons = {{{20, 0}, {30, 0}, {30, 10}}};
  EXPECT_NO_THROW(validate_regions(r, 40, 30));
  const cv::Mat m = region_mask(r, 40, 30);
  EXPECT_EQ(m.at<uchar>(5, 5), 255);
  EXPECT_EQ(m.at<uchar>(2, 29), 255);
  EXPECT_EQ(m.at<uchar>(20, 20), 0);
  r.rects = {{35, 0, 10, 10}};
  try {
    validate_regions(r, 40, 30, "project.json: regions");
    FAIL() << "a region off the image was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("project.json: regions 35,0,10,10"), std::string::npos)
        << e.what();
  }
  r.rects = {{2147483000, 0, 2000, 10}};  // no overflow into "inside"
  EXPECT_THROW(validate_regions(r, 40, 30), InputError);
}

}  // namespace
}  // namespace inkflow
