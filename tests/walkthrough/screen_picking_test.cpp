// Clicking on the painting in the viewer (issue 5): a window pixel and the
// painting point under it are each other's image through the scene camera.
#include "walkthrough/screen_picking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inkflow {
namespace {

TEST(ScreenPicking, AFrontalCameraSeesThePaintingCentreInTheMiddle) {
  SceneCamera c;
  c.position = {8, -5, 12};  // over the centre of a 1600 x 1000 painting at 0.01 units/px
  c.target = {8, -5, 0};
  const auto s = painting_to_screen(c, 1280, 720, {800, 500}, 0, 0.01);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->x, 640, 1e-6);
  EXPECT_NEAR(s->y, 360, 1e-6);
  // 100 px above the centre: the view is 2 * 12 * tan(22.5 deg) / 0.01 =
  // 994.1 painting px high on 720 screen px.
  const auto above = painting_to_screen(c, 1280, 720, {800, 400}, 0, 0.01);
  ASSERT_TRUE(above);
  EXPECT_NEAR(above->y, 360 - 100 * 720 / (2 * 12 * std::tan(M_PI / 8) / 0.01), 1e-6);
  EXPECT_NEAR(above->x, 640, 1e-6);
}

TEST(ScreenPicking, ScreenAndPaintingRoundTripForAnObliqueCamera) {
  SceneCamera c;
  c.position = {11, -2, 9};
  c.target = {7, -6, 0.5};
  c.fov_deg = 50;
  for (double depth : {0.0, 60.0})
    for (const Vec2& p : {Vec2{100, 200}, Vec2{800, 500}, Vec2{1500, 950}}) {
      const auto s = painting_to_screen(c, 1280, 720, p, depth, 0.01);
      ASSERT_TRUE(s);
      const auto back = screen_to_painting(c, 1280, 720, *s, depth, 0.01);
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->x, p.x, 1e-6);
      EXPECT_NEAR(back->y, p.y, 1e-6);
    }
  // A plane behind the camera is not hit.
  EXPECT_FALSE(screen_to_painting(c, 1280, 720, {640, 360}, 2000, 0.01));
}

}  // namespace
}  // namespace inkflow
