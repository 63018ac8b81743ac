// The 2.5D scene (issue 5, Sec. 4.1): Intelligent Scissors snap scribbled
// points to the object's edge; heights meet their scribbles and the outline
// stays at 0; the background has the objects inpainted; layers sit at depth.
#include "walkthrough/scene_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {
namespace {

cv::Mat rock_painting() {
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::ellipse(img, {200, 150}, {100, 70}, 0, 0, 360, cv::Scalar(90, 95, 100), cv::FILLED);
  return img;
}

/// Distance from p to the ellipse (200, 150), semi-axes 100, 70 (sampled).
double to_ellipse(const Vec2& p) {
  double best = 1e30;
  for (int k = 0; k < 2000; ++k) {
    const double a = 2 * M_PI * k / 2000;
    best = std::min(best, distance(p, {200 + 100 * std::cos(a), 150 + 70 * std::sin(a)}));
  }
  return best;
}

TEST(SceneBuilder, IntelligentScissorsSnapToTheEdge) {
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

TEST(SceneBuilder, HeightsMeetTheirScribblesAndTheOutlineStaysAtZero) {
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

TEST(SceneBuilder, ObjectsAreCutOutLiftedAndInpaintedAway) {
  const cv::Mat img = rock_painting();
  SceneObjectSpec rock;
  rock.name = "rock";
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    rock.polygon.push_back({200 + 104 * std::cos(a), 150 + 74 * std::sin(a)});
  }
  rock.depth = 80;
  rock.heights = {{{{190, 150}, {210, 150}}, 30.0}};
  cv::Mat water = cv::Mat::zeros(img.size(), CV_8U);
  water(cv::Rect(0, 240, 400, 60)).setTo(255);
  SceneOptions o;
  const Scene sc = build_scene(img, {rock}, water, 5, o, "test.json");
  ASSERT_EQ(sc.objects.size(), 1u);
  // Inpainted: the rock's middle is paper-coloured in the background, far pixels unchanged.
  EXPECT_GT(sc.background.at<cv::Vec3b>(150, 200)[0], 150);
  EXPECT_EQ(sc.background.at<cv::Vec3b>(10, 10), img.at<cv::Vec3b>(10, 10));
  // The texture's alpha is the cut-out.
  EXPECT_EQ(sc.objects[0].texture.at<cv::Vec4b>(150, 200)[3], 255);
  EXPECT_EQ(sc.objects[0].texture.at<cv::Vec4b>(10, 10)[3], 0);
  const auto layers = scene_layers(sc, o);
  ASSERT_EQ(layers.size(), 3u);  // background, flow plane, rock
  EXPECT_EQ(layers[0].name, "background");
  for (const auto& p : layers[0].positions) EXPECT_EQ(p[2], 0.0);
  for (const auto& p : layers[1].positions) EXPECT_NEAR(p[2], 5 * o.units_per_pixel, 1e-12);
  double zmax = 0, zmin = 1e30;
  for (const auto& p : layers[2].positions)
    zmax = std::max(zmax, p[2]), zmin = std::min(zmin, p[2]);
  EXPECT_NEAR(zmin, 80 * o.units_per_pixel, 1e-9);        // the outline at the object's depth
  EXPECT_GT(zmax, (80 + 15) * o.units_per_pixel);         // lifted towards the scribble
  EXPECT_LE(zmax, (80 + 30) * o.units_per_pixel + 1e-9);  // no higher than it
  // Front faces towards +z.
  for (const auto& t : layers[2].triangles) {
    const auto &a = layers[2].positions[t[0]], &b = layers[2].positions[t[1]],
               &c = layers[2].positions[t[2]];
    EXPECT_GT((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]), 0.0);
  }
  // Bad objects name themselves.
  SceneObjectSpec off = rock;
  off.polygon[3] = {900, 100};
  try {
    build_scene(img, {off}, {}, 0, o, "test.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene object 0 (rock)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace inkflow
