// Tours through the 2.5D scene (issue 13, item 5): preset moves that loop,
// keyframed moves that pass through their keys, frames that show the move.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/camera_tour.h"
#include "app/pipeline/scene_pipeline.h"
#include "core/error.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;
using namespace pipeline;

double gap(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(Tour, PresetsMoveAndComeBack) {
  SceneCamera start;
  start.position = {4, -2, 8};
  start.target = {4, -2, 0};
  for (TourPath p : {TourPath::kDolly, TourPath::kOrbit, TourPath::kPan}) {
    const CameraTour t = preset_tour(p, start, 8.0, 6.0);
    EXPECT_LT(gap(t.at(0).position, start.position), 1e-12);
    EXPECT_LT(gap(t.at(6.0).position, t.at(0).position), 1e-9) << "a preset loops";
    double far = 0;
    for (double s = 0; s < 6; s += 0.25) far = std::max(far, gap(t.at(s).position, start.position));
    EXPECT_GT(far, 0.5) << static_cast<int>(p);
    // No jumps: neighbouring frames at 30 fps stay close.
    for (double s = 0; s < 6; s += 1 / 30.0)
      EXPECT_LT(gap(t.at(s).position, t.at(s + 1 / 30.0).position), 0.1);
  }
  // The dolly comes 35% closer; the orbit keeps its distance to the target.
  const CameraTour d = preset_tour(TourPath::kDolly, start, 8.0, 6.0);
  EXPECT_NEAR(gap(d.at(3.0).position, start.target), 0.65 * 8, 1e-9);
  const CameraTour o = preset_tour(TourPath::kOrbit, start, 8.0, 6.0);
  for (double s = 0; s < 6; s += 0.5) EXPECT_NEAR(gap(o.at(s).position, start.target), 8, 1e-9);
}

TEST(Tour, KeyframesArePassedThroughAndBadFilesNamed) {
  const fs::path dir = fs::temp_directory_path() / "inkflow_tour_keys";
  fs::create_directories(dir);
  const std::string keys = (dir / "keys.json").string();
  std::ofstream(keys) << R"({"keys": [
    {"time": 0, "camera": [4, -2, 8, 4, -2, 0]},
    {"time": 2, "camera": [6, -2, 6, 4, -2, 0], "fov": 40},
    {"time": 5, "camera": [2, -1, 7, 3, -2, 0]}
  ]})";
  const CameraTour t = read_tour_keys(keys, 0);
  EXPECT_DOUBLE_EQ(t.seconds, 5.0);
  EXPECT_LT(gap(t.at(2.0).position, {6, -2, 6}), 1e-9);
  EXPECT_NEAR(t.at(2.0).fov_deg, 40, 1e-9);
  EXPECT_LT(gap(t.at(4.999).position, {2, -1, 7}), 1e-2);
  EXPECT_GT(gap(t.at(1.0).position, {4, -2, 8}), 0.1);
  const std::string bad = (dir / "bad.json").string();
  auto expect_error = [&](const std::string& text, const std::string& what) {
    std::ofstream(bad) << text;
    try {
      read_tour_keys(bad, 0);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(
      R"({"keys": [{"time": 0, "camera": [1,2,3,4,5,6]}, {"time": 0, "camera": [1,2,3,4,5,7]}]})",
      "increase");
  expect_error(
      R"({"keys": [{"time": 0, "camera": [1,2,3,4,5]}, {"time": 1, "camera": [1,2,3,4,5,7]}]})",
      "camera");
  expect_error(
      R"({"keys": [{"time": 0, "camera": [1,2,3,1,2,3]}, {"time": 1, "camera": [1,2,3,4,5,7]}]})",
      "its target");
  expect_error(R"({"keyz": []})", "keys");
  fs::remove_all(dir);
}

TEST(Tour, FramesShowTheMoveAndTheLoopCloses) {
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  const test::SyntheticProject sp =
      test::write_synthetic_project(o, "inkflow_tour_test", [](SynthPainting&, Project& pr) {
        SceneObjectSpec rock;
        rock.name = "rock";
        for (int k = 0; k < 20; ++k) {
          const double a = 2 * M_PI * k / 20;
          rock.polygon.push_back({350 + 36 * std::cos(a), 170 + 36 * std::sin(a)});
        }
        rock.depth = 150;
        pr.scene_objects = {rock};
      });
  SceneOptions so;
  const Scene scene = project_scene(sp.project, sp.file, so);
  NullProgress np;
  const int frames = 20;
  const auto anim = prepare_animation(sp.project, sp.file, frames, 1u, np, 10);
  const CameraTour tour = preset_tour(TourPath::kOrbit, camera_from(default_camera(scene, so)),
                                      scene.painting.cols * so.units_per_pixel, 2.0);
  ShotRenderer r(scene, anim.get(), so, 320, 180);
  std::vector<cv::Mat> f;
  for (int k = 0; k <= frames; ++k) f.push_back(r.render(tour.at(k / 10.0), k));
  auto diff = [](const cv::Mat& a, const cv::Mat& b) {
    cv::Mat d;
    cv::absdiff(a, b, d);
    return cv::mean(d)[0];
  };
  const double moved = diff(f[0], f[frames / 4]);
  const double closed = diff(f[0], f[frames]);
  std::printf("orbit tour: frame 0 vs a quarter in %.2f grey, frame %d vs 0 %.3f grey\n", moved,
              frames, closed);
  EXPECT_GT(moved, 5.0);
  EXPECT_LT(closed, 0.5);
  // The same camera and frame as render_shot gives.
  const cv::Mat once = render_shot(scene, anim.get(), so, tour.at(0.5), 5, 320, 180);
  EXPECT_LT(diff(once, f[5]), 0.01);
}

}  // namespace
}  // namespace inkflow
