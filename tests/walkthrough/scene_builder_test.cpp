// The 2.5D scene (issue 5, Sec. 4.1): the background has the objects
// inpainted; layers sit at depth.
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_gltf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "tests/fixtures/rock_painting.h"

namespace inkflow {
namespace {

using test::rock_painting;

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
  // In front of their depths by their z_offset (nothing z-fights in other renderers).
  const double fz = layers[1].extras.at("z_offset").get<double>();
  const double oz = layers[2].extras.at("z_offset").get<double>();
  EXPECT_GT(fz, 0.0);
  EXPECT_GT(oz, fz);
  for (const auto& p : layers[1].positions) EXPECT_NEAR(p[2], (5 + fz) * o.units_per_pixel, 1e-12);
  double zmax = 0, zmin = 1e30;
  for (const auto& p : layers[2].positions)
    zmax = std::max(zmax, p[2]), zmin = std::min(zmin, p[2]);
  EXPECT_NEAR(zmin, (80 + oz) * o.units_per_pixel, 1e-9);      // the outline at the object's depth
  EXPECT_GT(zmax, (80 + oz + 15) * o.units_per_pixel);         // lifted towards the scribble
  EXPECT_LE(zmax, (80 + oz + 30) * o.units_per_pixel + 1e-9);  // no higher than it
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
