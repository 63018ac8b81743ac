// The scene objects' meshes (issue 5, Sec. 4.1): constrained Delaunay with the
// painting's edges, refined: no triangle crosses the outline, every angle is
// >= 20 degrees, the mesh covers exactly the outline and follows the edges.
#include "walkthrough/object_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {
namespace {

/// A rock: a dark blob with lighter painted lines across it on paper.
cv::Mat rock_painting() {
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::ellipse(img, {200, 150}, {120, 80}, 0, 0, 360, cv::Scalar(90, 95, 100), cv::FILLED);
  cv::line(img, {110, 120}, {290, 140}, cv::Scalar(30, 30, 30), 3);
  cv::line(img, {150, 200}, {260, 90}, cv::Scalar(30, 30, 30), 3);
  cv::ellipse(img, {200, 160}, {50, 30}, 0, 0, 300, cv::Scalar(160, 165, 170), 2);
  return img;
}

/// A polygon round the rock with a sharp spike (a 20-degree corner) and a notch.
Polyline rock_outline() {
  Polyline p;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    p.push_back({200 + 125 * std::cos(a), 150 + 85 * std::sin(a)});
  }
  p.insert(p.begin() + 1, Vec2{345, 160});  // spike
  p[14] = {200 + 60 * std::cos(2 * M_PI * 13 / 24), 150 + 40 * std::sin(2 * M_PI * 13 / 24)};
  return p;
}

bool cross_properly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  const double e = 1e-9;
  return ((d1 > e && d2 < -e) || (d1 < -e && d2 > e)) &&
         ((d3 > e && d4 < -e) || (d3 < -e && d4 > e));
}

TEST(ObjectMesh, StaysInsideTheOutlineWithGoodAnglesAndFollowsTheEdges) {
  const cv::Mat img = rock_painting();
  const Polyline outline = rock_outline();
  const ObjectMesh m = mesh_object(img, outline);
  ASSERT_GT(m.triangles.size(), 100u);
  ASSERT_GE(m.constraints.size(), 4u);  // the painted lines and the ellipse's rim
  std::printf("%zu triangles, %zu vertices, %zu edge constraints, min angle %.2f deg\n",
              m.triangles.size(), m.vertices.size(), m.constraints.size(), m.min_angle_deg());
  EXPECT_GE(m.min_angle_deg(), 20.0);
  // No triangle crosses the outline; each lies inside it; the areas add up.
  double area = 0, longest = 0;
  for (const auto& t : m.triangles) {
    const Vec2 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double s = 0.5 * cross(b - a, c - a);
    EXPECT_GT(s, 0.0);  // one orientation throughout
    area += s;
    EXPECT_TRUE(point_in_polygon((a + b + c) * (1.0 / 3), m.outline));
    const Vec2 e[3][2] = {{a, b}, {b, c}, {c, a}};
    for (const auto& edge : e) {
      longest = std::max(longest, distance(edge[0], edge[1]));
      for (std::size_t k = 0; k < m.outline.size(); ++k)
        EXPECT_FALSE(
            cross_properly(edge[0], edge[1], m.outline[k], m.outline[(k + 1) % m.outline.size()]));
    }
  }
  EXPECT_NEAR(area, std::abs(polygon_area(m.outline)), 1e-6 * area);
  EXPECT_LE(longest, 24.0 + 1e-9);
  // The mesh follows the painted edges: the midpoint of every constraint
  // segment lies on a mesh edge.
  for (const auto& s : m.constraints) {
    const Vec2 mid = (s[0] + s[1]) * 0.5;
    double best = 1e30;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        best = std::min(best,
                        point_segment_distance(mid, m.vertices[t[k]], m.vertices[t[(k + 1) % 3]]));
    EXPECT_LT(best, 1e-6);
  }
  // Chamfering moved the outline by at most 1.5 px.
  for (const Vec2& p : m.outline) {
    double best = 1e30;
    for (std::size_t k = 0; k < outline.size(); ++k)
      best =
          std::min(best, point_segment_distance(p, outline[k], outline[(k + 1) % outline.size()]));
    EXPECT_LT(best, 1.5 + 1e-9);
  }
}

TEST(ObjectMesh, BadOutlinesAreInputErrors) {
  const cv::Mat img = rock_painting();
  const Polyline bowtie = {{10, 10}, {100, 100}, {100, 10}, {10, 100}};
  EXPECT_THROW(mesh_object(img, bowtie, {}, "rock"), InputError);
  const Polyline flat = {{10, 10}, {50, 10}, {90, 10}};
  EXPECT_THROW(mesh_object(img, flat, {}, "rock"), InputError);
  EXPECT_THROW(mesh_object(img, {{1, 1}, {2, 2}}, {}, "rock"), InputError);
  try {
    mesh_object(img, bowtie, {}, "rock 2");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rock 2"), std::string::npos);
  }
}

}  // namespace
}  // namespace inkflow
