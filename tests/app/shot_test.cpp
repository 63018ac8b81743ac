// Shots of the 2.5D scene (issue 5, "Headless and tested"): a frontal shot
// shows the painting where expected; two cameras give parallax (a near object
// shifts more than the background); the water carries the animated strokes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "app/scene_pipeline.h"
#include "core/image_io.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

struct ShotScene {
  Project project;
  std::string file;
  Scene scene;
  std::unique_ptr<app::AnimationScene> animation;
  SceneOptions options;
};

/// Seed 41's painting with its upper rock lifted (depth in px) and the water plane at 0.
ShotScene make_scene(double rock_depth) {
  ShotScene s;
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  const SynthPainting p = generate_synthetic_painting(o);
  const fs::path dir = fs::temp_directory_path() / "inkflow_shot_test";
  fs::create_directories(dir);
  write_image((dir / "painting.png").string(), p.image);
  Project& pr = s.project;
  pr.painting = "painting.png";
  pr.regions = {p.truth.flow_region};
  pr.field.direction = p.truth.flow.direction;
  SceneObjectSpec rock;
  rock.name = "rock";
  for (int k = 0; k < 20; ++k) {
    const double a = 2 * M_PI * k / 20;
    rock.polygon.push_back({350 + 36 * std::cos(a), 170 + 36 * std::sin(a)});
  }
  rock.depth = rock_depth;
  pr.scene_objects = {rock};
  s.file = (dir / "project.json").string();
  write_project(s.file, pr);
  s.project = read_project(s.file, ExtractOptions().to_json(), app::animation_schema());
  s.scene = app::project_scene(s.project, s.file, s.options);
  NullProgress np;
  s.animation = app::prepare_animation(s.project, s.file, std::nullopt, 1u, np);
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
  const cv::Mat shot = grey(app::render_shot(s.scene, s.animation.get(), s.options, cam, 0, W, H));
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
  const cv::Mat a = app::render_shot(s.scene, s.animation.get(), s.options, left, 0, W, H);
  const cv::Mat b = app::render_shot(s.scene, s.animation.get(), s.options, right, 0, W, H);
  // Screen windows: round the rock, and on the background (the bank, top left).
  const double rock_shift = shift(a, b, {380, 170, 128, 128});
  const double bank_shift = shift(a, b, {40, 20, 128, 64});
  std::printf("parallax: near rock shifts %.1f px, the background %.1f px\n", rock_shift,
              bank_shift);
  EXPECT_GT(bank_shift, 5.0);
  EXPECT_GT(rock_shift, 1.2 * bank_shift);
  // The water carries the animation: at 3 s the water differs, the bank does not.
  const cv::Mat later = app::render_shot(s.scene, s.animation.get(), s.options, left, 90, W, H);
  cv::Mat d;
  cv::absdiff(grey(a), grey(later), d);
  const double water = cv::mean(d(cv::Rect(100, 250, 600, 300)))[0];
  const double bank = cv::mean(d(cv::Rect(40, 20, 128, 40)))[0];
  std::printf("shot at 3 s vs 0 s: water %.2f grey levels, bank %.2f\n", water, bank);
  EXPECT_GT(water, 1.0);
  EXPECT_LT(bank, 0.05);
}

}  // namespace
}  // namespace inkflow
