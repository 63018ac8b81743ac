// The viewer's camera and input, without a display (issue 12 item 5).
#include "walkthrough/camera_controller.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inkflow {
namespace {

double dist(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

SceneCamera home() {
  SceneCamera c;
  c.position = {2, 1, 10};
  c.target = {1, 0, 0};
  c.fov_deg = 40;
  return c;
}

TEST(CameraController, ResetLooksAtTheHomeTarget) {
  CameraController cam(home(), 2.0);
  EXPECT_LT(dist(cam.target(), home().target), 1e-9);
  EXPECT_LT(dist(cam.position(), home().position), 1e-12);
  EXPECT_EQ(cam.fov(), 40);
  cam.look(100, -50);
  cam.walk(1, 0, 1, 3);
  cam.zoom(4);
  cam.reset();
  EXPECT_LT(dist(cam.camera().target, home().target), 1e-9);
  EXPECT_EQ(cam.camera().fov_deg, 40);
}

TEST(CameraController, OrbitKeepsThePointAheadLookTurnsInPlace) {
  CameraController cam(home(), 2.0);
  const Vec3 t = cam.target(), p = cam.position();
  cam.orbit(200, 30);
  EXPECT_LT(dist(cam.target(), t), 1e-9);   // the orbited point stays
  EXPECT_GT(dist(cam.position(), p), 0.5);  // the camera went round it
  EXPECT_NEAR(dist(cam.position(), t), dist(p, t), 1e-9);
  const Vec3 q = cam.position();
  cam.look(-150, 0);
  EXPECT_LT(dist(cam.position(), q), 1e-12);  // looking does not move
  EXPECT_GT(dist(cam.target(), t), 0.5);
  // Pitch is clamped: looking far up stops short of straight up.
  cam.look(0, -1e6);
  EXPECT_NEAR(cam.forward()[1], std::sin(1.5), 1e-9);
}

TEST(CameraController, WalksAtItsSpeedAndZoomIsBounded) {
  CameraController cam(home(), 2.0);
  const Vec3 p = cam.position(), f = cam.forward();
  cam.walk(0, 0, 1, 1.5);  // 3 scene units forward
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(cam.position()[k], p[k] + 3 * f[k], 1e-9);
  cam.walk(0, 1, 0, 0.5);  // 1 unit up
  EXPECT_NEAR(cam.position()[1], p[1] + 3 * f[1] + 1, 1e-9);
  cam.zoom(1000);
  EXPECT_EQ(cam.fov(), 10);
  cam.zoom(-1000);
  EXPECT_EQ(cam.fov(), 100);
}

TEST(InputEdges, APressIsTheFirstFrameDown) {
  InputEdges e;
  EXPECT_FALSE(e.pressed(80, false));
  EXPECT_TRUE(e.pressed(80, true));
  EXPECT_FALSE(e.pressed(80, true));   // held
  EXPECT_FALSE(e.pressed(81, false));  // another key has its own state
  EXPECT_FALSE(e.pressed(80, false));
  EXPECT_TRUE(e.pressed(80, true));  // pressed again
  EXPECT_FALSE(e.pressed(-1, true));
}

}  // namespace
}  // namespace inkflow
