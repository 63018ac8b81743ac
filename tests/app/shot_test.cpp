// Shots of the 2.5D scene (issue 5, "Headless and tested"): a frontal shot
// shows the painting where expected; two cameras give parallax (a near object
// shifts more than the background); the water carries the animated strokes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/scene_pipeline.h"
#include "core/image_io.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

struct ShotScene {
  Project project;
  std::string file;
  Scene scene;
  std::unique_ptr<pipeline::AnimationScene> animation;
  SceneOptions options;
};

/// Seed 41's painting with its upper rock lifted (depth in px) and the water plane at 0.
ShotScene make_scene(double rock_depth, const std::string& folder = "inkflow_shot_test") {
  ShotScene s;
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  const test::SyntheticProject sp =
      test::write_synthetic_project(o, folder, [&](SynthPainting&, Project& pr) {
        SceneObjectSpec rock;
        rock.name = "rock";
        for (int k = 0; k < 20; ++k) {
          const double a = 2 * M_PI * k / 20;
          rock.polygon.push_back({350 + 36 * std::cos(a), 170 + 36 * std::sin(a)});
        }
        rock.depth = rock_depth;
        pr.scene_objects = {rock};
      });
  s.project = sp.project;
  s.file = sp.file;
  s.scene = pipeline::project_scene(s.project, s.file, s.options);
  NullProgress np;
  s.animation = pipeline::prepare_animation(s.project, s.file, std::nullopt, 1u, np);
  return s;
}

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

TEST(Shot, AFrontalShotShowsThePaintingWhereExpected) {
  const ShotScene s = make_scene(0);  // the rock on the painting's plane
  const SceneCamera cam = camera_from(default_camera(s.scene, s.options));
  const int W = 800, H = 600;
  const cv::Mat shot =
      grey(pipeline::render_shot(s.scene, s.animation.get(), s.options, cam, 0, W, H));
  // Facing the painting's centre: painting px -> screen px is a scale about the centres.
  const double u = s.options.units_per_pixel;
  const double dist = cam.position[2] - cam.target[2];
  const double visible = 2 * dist * std::tan(0.5 * cam.fov_deg * M_PI / 180) / u;  // painting px
  const double scale = H / visible;
  const cv::Mat painting = grey(s.scene.painting);
  double diff = 0;
  int n = 0;
  for (int y = 140; y < 200; ++y)
    for (int x = 320; x < 380; ++x) {  // inside the rock's outline
      const double sx = W / 2.0 + (x + 0.5 - painting.cols / 2.0) * scale;
      const double sy = H / 2.0 + (y + 0.5 - painting.rows / 2.0) * scale;
      diff +=
          std::abs(shot.at<uchar>(cvRound(sy - 0.5), cvRound(sx - 0.5)) - painting.at<uchar>(y, x));
      ++n;
    }
  std::printf("frontal shot vs painting inside the rock: %.2f grey levels (%d px)\n", diff / n, n);
  EXPECT_LT(diff / n, 6.0);
}

/// The shift of a window of b against a (phase correlation), screen px.
double shift(const cv::Mat& a, const cv::Mat& b, const cv::Rect& r) {
  cv::Mat fa, fb;
  grey(a)(r).convertTo(fa, CV_64F);
  grey(b)(r).convertTo(fb, CV_64F);
  const cv::Point2d d = cv::phaseCorrelate(fa, fb);
  return std::hypot(d.x, d.y);
}

TEST(Shot, TwoCamerasGiveParallaxAndTheWaterMoves) {
  const ShotScene s = make_scene(150);  // the rock 150 px in front
  SceneCamera left = camera_from(default_camera(s.scene, s.options)), right = left;
  right.position[0] += 0.4, right.target[0] += 0.4;  // 40 px to the right, same direction
  const int W = 800, H = 600;
  const cv::Mat a = pipeline::render_shot(s.scene, s.animation.get(), s.options, left, 0, W, H);
  const cv::Mat b = pipeline::render_shot(s.scene, s.animation.get(), s.options, right, 0, W, H);
  // Screen windows: on the rock (mostly the rock, so its shift is the
  // strongest peak), and on the background (the bank, top left).
  const double rock_shift = shift(a, b, {372, 118, 128, 128});
  const double bank_shift = shift(a, b, {40, 20, 128, 64});
  std::printf("parallax: near rock shifts %.1f px, the background %.1f px\n", rock_shift,
              bank_shift);
  EXPECT_GT(bank_shift, 5.0);
  EXPECT_GT(rock_shift, 1.2 * bank_shift);
  // The water carries the animation: at 3 s the water differs, the bank does not.
  const cv::Mat later =
      pipeline::render_shot(s.scene, s.animation.get(), s.options, left, 90, W, H);
  cv::Mat d;
  cv::absdiff(grey(a), grey(later), d);
  const double water = cv::mean(d(cv::Rect(100, 250, 600, 300)))[0];
  const double bank = cv::mean(d(cv::Rect(40, 20, 128, 40)))[0];
  std::printf("shot at 3 s vs 0 s: water %.2f grey levels, bank %.2f\n", water, bank);
  EXPECT_GT(water, 1.0);
  EXPECT_LT(bank, 0.05);
}

TEST(Shot, AScribbleInTheViewerAddsAnObjectToTheProject) {
  ShotScene s = make_scene(0, "inkflow_scribble_test");
  // Eight clicks 10 px outside the lower rock (centre about (508, 412), radius about 32).
  Polyline clicks;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * M_PI * k / 8;
    clicks.push_back({508 + 42 * std::cos(a), 412 + 42 * std::sin(a)});
  }
  const ScribbleResult r = pipeline::add_scribbled_object(s.project, s.file, s.options, clicks);
  std::printf("scribble: %s\n", r.message.c_str());
  ASSERT_TRUE(r.scene);
  ASSERT_EQ(r.scene->objects.size(), 2u);
  const double area = std::abs(polygon_area(r.scene->objects[1].outline));
  std::printf("scribbled outline: %.0f px^2 against the rock's %.0f\n", area, M_PI * 32 * 32);
  EXPECT_GT(area, 0.6 * M_PI * 32 * 32);
  EXPECT_LT(area, 1.4 * M_PI * 32 * 32);
  // The project file has it, and reads back.
  const Project again = pipeline::read_project_file(s.file);
  ASSERT_EQ(again.scene_objects.size(), 2u);
  EXPECT_EQ(again.scene_objects[1].name, "object 2");
  EXPECT_EQ(again.scene_objects[1].scribble.size(), 8u);
  EXPECT_EQ(s.project.scene_objects.size(), 2u);
  // A scribble off the painting changes nothing.
  Polyline off = clicks;
  off[2] = {5000, 10};
  const ScribbleResult bad = pipeline::add_scribbled_object(s.project, s.file, s.options, off);
  EXPECT_FALSE(bad.scene);
  EXPECT_NE(bad.message.find("not added"), std::string::npos) << bad.message;
  EXPECT_EQ(pipeline::read_project_file(s.file).scene_objects.size(), 2u);
}

}  // namespace
}  // namespace inkflow
