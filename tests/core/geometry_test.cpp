#include "core/geometry.h"

#include <gtest/gtest.h>

namespace inkflow {
namespace {

TEST(Rect, InsideImage) {
  EXPECT_TRUE((Rect{0, 0, 10, 10}).inside_image(10, 10));
  EXPECT_FALSE((Rect{1, 0, 10, 10}).inside_image(10, 10));
  EXPECT_FALSE((Rect{-1, 0, 5, 5}).inside_image(10, 10));
  // Corners near INT_MAX do not overflow into "inside".
  EXPECT_FALSE((Rect{2147483000, 0, 2000, 10}).inside_image(10, 10));
  EXPECT_FALSE((Rect{0, 5, 10, 2147483647}).inside_image(10, 10));
}

TEST(Polyline, ResampleKeepsEndsAndSpacing) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}};
  const auto r = resample_polyline(line, 1.0);
  ASSERT_EQ(r.size(), 21u);
  EXPECT_DOUBLE_EQ(r.front().x, 0.0);
  EXPECT_DOUBLE_EQ(r.back().y, 10.0);
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_NEAR(distance(r[i - 1], r[i]), 1.0, 1e-9);
}

TEST(Polyline, ProjectionFindsFoot) {
  const Polyline line{{0, 0}, {10, 0}};
  const auto arc = cumulative_arc_length(line);
  const auto p = project_onto_polyline({4, 3}, line, arc);
  EXPECT_NEAR(p.distance, 3.0, 1e-12);
  EXPECT_NEAR(p.arc_length, 4.0, 1e-12);
}

TEST(Polygon, SelfIntersectionAndArea) {
  const Polyline square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline bowtie{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  EXPECT_FALSE(polygon_self_intersects(square));
  EXPECT_TRUE(polygon_self_intersects(bowtie));
  EXPECT_NEAR(std::abs(polygon_area(square)), 100.0, 1e-12);
  EXPECT_TRUE(point_in_polygon({5, 5}, square));
  EXPECT_FALSE(point_in_polygon({15, 5}, square));
}

}  // namespace
}  // namespace inkflow
