// The viewer's scribble tool (issue 5): O, clicks round an object, Enter —
// played in as events into a real window (needs a display: ctest runs it
// under xvfb-run; without a display it is skipped) and into the headless
// backend (EGL, no display; issue 12).
#include "walkthrough/viewer.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/video_reader.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/scene_gltf.h"
#include "walkthrough/screen_picking.h"

namespace inkflow {
namespace {

/// The scribble tool played in: O, eight clicks round the rock, Enter.
void scribble_round_the_rock(bool headless) {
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
  o.headless = headless;
  o.width = 640, o.height = 480;
  o.max_frames = 14;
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
  o.screenshot = (std::filesystem::temp_directory_path() /
                  (headless ? "inkflow_viewer_headless.png" : "inkflow_viewer_window.png"))
                     .string();
  std::filesystem::remove(o.screenshot);
  const ViewerStats st = run_viewer(scene, so, nullptr, o);
  EXPECT_EQ(st.frames, 14);
  ASSERT_EQ(calls, 1);
  ASSERT_EQ(got.size(), want.size());
  double worst = 0;
  for (std::size_t k = 0; k < want.size(); ++k) worst = std::max(worst, distance(got[k], want[k]));
  std::printf("viewer (%s): 8 clicked points land within %.3f px of where they were aimed\n",
              headless ? "headless" : "window", worst);
  EXPECT_LT(worst, 0.5);
  // The last frame, written on close, shows the painting: the dark rock at
  // the home camera's view of its centre, the paper near its lower right
  // corner (the HUD's text is at the upper left).
  const cv::Mat shot = cv::imread(o.screenshot);
  ASSERT_FALSE(shot.empty()) << o.screenshot;
  EXPECT_EQ(shot.cols, 640);
  const auto centre = painting_to_screen(cam, o.width, o.height, {200, 150}, 0, so.units_per_pixel);
  const auto paper = painting_to_screen(cam, o.width, o.height, {380, 285}, 0, so.units_per_pixel);
  ASSERT_TRUE(centre && paper);
  cv::Mat grey;
  cv::cvtColor(shot, grey, cv::COLOR_BGR2GRAY);
  const int rock_grey = grey.at<uchar>(cvRound(centre->y), cvRound(centre->x));
  const int light = grey.at<uchar>(cvRound(paper->y), cvRound(paper->x));
  std::printf("viewer (%s): rock centre grey %d, paper grey %d\n", headless ? "headless" : "window",
              rock_grey, light);
  EXPECT_LT(rock_grey, 130);
  EXPECT_NEAR(light, 226, 12);  // the paper, BGR (210, 225, 235)
}

TEST(Viewer, ClickedScribblePointsLandOnThePainting) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this under xvfb-run)";
  scribble_round_the_rock(false);
}

TEST(Viewer, HeadlessRunsTheSameScriptWithoutADisplay) {
  try {
    HeadlessGlContext probe(16, 16);
  } catch (const ProcessingError& e) {
    GTEST_SKIP() << "no EGL context: " << e.what();
  }
  scribble_round_the_rock(true);
}

TEST(Viewer, VRecordsAVideoOfTheViewAndAPaintingWithoutObjectsOpens) {
  try {
    HeadlessGlContext probe(16, 16);
  } catch (const ProcessingError& e) {
    GTEST_SKIP() << "no EGL context: " << e.what();
  }
  // No objects: the painting as one plane, and the scribble tool still on.
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::circle(img, {160, 120}, 50, cv::Scalar(60, 60, 60), cv::FILLED);
  const SceneOptions so;
  const Scene scene = build_scene(img, {}, {}, 0, so, "test");
  EXPECT_TRUE(scene.objects.empty());
  ViewerOptions o;
  o.headless = true;
  o.width = 320, o.height = 240;
  o.max_frames = 16;
  o.recording = (std::filesystem::temp_directory_path() / "inkflow_viewer_rec.mp4").string();
  std::filesystem::remove(o.recording);
  o.on_scribble = [](const Polyline&) { return ScribbleResult{"no", std::nullopt}; };
  o.script.push_back({2, ViewerEvent::Kind::kKey, GLFW_KEY_V, {}});
  o.script.push_back({5, ViewerEvent::Kind::kKey, GLFW_KEY_W, {}});  // the camera moves in
  o.script.push_back({6, ViewerEvent::Kind::kKey, GLFW_KEY_W, {}});
  o.script.push_back({12, ViewerEvent::Kind::kKey, GLFW_KEY_V, {}});
  const ViewerStats st = run_viewer(scene, so, nullptr, o);
  EXPECT_EQ(st.frames, 16);
  VideoReader r(o.recording);
  std::vector<cv::Mat> frames;
  while (auto f = r.next()) frames.push_back(*f);
  std::printf("viewer: V ... V recorded %zu frames of %dx%d\n", frames.size(), r.width(),
              r.height());
  ASSERT_EQ(frames.size(), 10u);  // frames 2..11
  EXPECT_EQ(r.width(), 320);
  // It shows the painting (the dark disc in the middle), not the HUD's black.
  cv::Mat grey;
  cv::cvtColor(frames[0], grey, cv::COLOR_BGR2GRAY);
  EXPECT_LT(grey.at<uchar>(120, 160), 100);
  EXPECT_GT(grey.at<uchar>(200, 300), 180);
  std::filesystem::remove(o.recording);
}

}  // namespace
}  // namespace inkflow
