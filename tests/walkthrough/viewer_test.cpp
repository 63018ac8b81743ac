// The viewer's scribble tool (issue 5): O, clicks round an object, Enter —
// played in as events into a real window (needs a display: ctest runs it
// under xvfb-run; without a display it is skipped).
#include "walkthrough/viewer.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "walkthrough/scene_gltf.h"
#include "walkthrough/screen_picking.h"

namespace inkflow {
namespace {

TEST(Viewer, ClickedScribblePointsLandOnThePainting) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this under xvfb-run)";
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::ellipse(img, {200, 150}, {100, 70}, 0, 0, 360, cv::Scalar(90, 95, 100), cv::FILLED);
  SceneObjectSpec rock;
  rock.name = "rock";
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * M_PI * k / 12;
    rock.polygon.push_back({300 + 30 * std::cos(a), 230 + 20 * std::sin(a)});
  }
  const SceneOptions so;
  const Scene scene = build_scene(img, {rock}, {}, 0, so, "test");
  ViewerOptions o;
  o.width = 640, o.height = 480;
  o.max_frames = 14;
  o.screenshot.clear();
  // Where the viewer's home camera shows eight points round the painted rock.
  const SceneCamera cam = camera_from(default_camera(scene, so));
  Polyline want;
  o.script.push_back({1, ViewerEvent::Kind::kKey, GLFW_KEY_O, {}});
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * M_PI * k / 8;
    want.push_back({200 + 112 * std::cos(a), 150 + 82 * std::sin(a)});
    const auto s = painting_to_screen(cam, o.width, o.height, want.back(), 0, so.units_per_pixel);
    ASSERT_TRUE(s);
    o.script.push_back({2 + k, ViewerEvent::Kind::kClick, 0, *s});
  }
  o.script.push_back({11, ViewerEvent::Kind::kKey, GLFW_KEY_ENTER, {}});
  Polyline got;
  int calls = 0;
  o.on_scribble = [&](const Polyline& points) {
    ++calls;
    got = points;
    ScribbleResult r;
    r.message = "scribbled";
    SceneObjectSpec spec;
    spec.name = "scribbled";
    spec.scribble = points;
    r.scene = build_scene(img, {rock, spec}, {}, 0, so, "test");
    return r;
  };
  const ViewerStats st = run_viewer(scene, so, nullptr, o);
  EXPECT_EQ(st.frames, 14);
  ASSERT_EQ(calls, 1);
  ASSERT_EQ(got.size(), want.size());
  double worst = 0;
  for (std::size_t k = 0; k < want.size(); ++k) worst = std::max(worst, distance(got[k], want[k]));
  std::printf("viewer: 8 clicked points land within %.3f px of where they were aimed\n", worst);
  EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace inkflow
