// Dynamic objects (issue 5, TVCG 2016 Sec. 5.1) through the whole pipeline: a
// boat painted on the water, lifted as a scene object and given a path,
// moves along it in the frames and in the 3D shots, its painted place shows
// water, and the strokes part around it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/scene_pipeline.h"
#include "core/image_io.h"
#include "core/polygon_mask.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

constexpr double kBoatX = 200, kBoatY = 250, kRadius = 22;

struct BoatScene {
  Project project;
  std::string file;
  Polyline outline;
  std::unique_ptr<pipeline::AnimationScene> animation;
};

/// Seed 41's painting (the stream flows left) with a dark boat painted at
/// (200, 250), crossing the stream downward at 1.5 px per frame.
BoatScene make_boat_scene(std::optional<int> loop_frames = std::nullopt) {
  BoatScene s;
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    s.outline.push_back({kBoatX + 23 * std::cos(a), kBoatY + 11 * std::sin(a)});
  }
  const test::SyntheticProject sp =
      test::write_synthetic_project(o, "inkflow_boat_test", [&](SynthPainting& p, Project& pr) {
        cv::ellipse(p.image, cv::Point(kBoatX, kBoatY), {20, 8}, 0, 0, 360, cv::Scalar(50, 55, 60),
                    cv::FILLED, cv::LINE_AA);
        SceneObjectSpec boat;
        boat.name = "boat";
        boat.polygon = s.outline;
        boat.depth = 2;
        pr.scene_objects = {boat};
        ProjectObject mover;
        mover.name = "boat";
        mover.path = {{kBoatX, kBoatY}, {kBoatX, 460}};
        mover.duration = 210 / (1.5 * 30);  // seconds for the path at 30 fps
        mover.radius = kRadius;
        mover.loop = false;
        pr.objects = {mover};
      });
  s.project = sp.project;
  s.file = sp.file;
  NullProgress np;
  s.animation = pipeline::prepare_animation(s.project, s.file, loop_frames, 1u, np, 30);
  return s;
}

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

cv::Mat outline_mask(const Polyline& outline, const Vec2& shift, cv::Size size) {
  Polyline moved = outline;
  for (Vec2& v : moved) v += shift;
  cv::Mat m = polygon_mask(moved, size);
  cv::erode(m, m, cv::Mat(), {-1, -1}, 2);  // the sprite's soft edge left out
  return m;
}

/// Ink (darkness below the background, grey levels / 255) inside mask.
double ink(const cv::Mat& frame, const cv::Mat& background, const cv::Mat& mask) {
  cv::Mat f, b;
  grey(frame).convertTo(f, CV_32F);
  grey(background).convertTo(b, CV_32F);
  cv::Mat d = cv::max(b - f, 0.0);
  d.setTo(0, mask == 0);
  return cv::sum(d)[0] / 255;
}

TEST(Boat, MovesAlongItsPathAndItsPlaceShowsWater) {
  const BoatScene s = make_boat_scene();
  const auto& sc = *s.animation;
  ASSERT_EQ(sc.boats.size(), 1u);
  ASSERT_TRUE(sc.wake);
  pipeline::FrameRenderer r(sc, sc.painting.cols, sc.painting.rows);
  const cv::Size size = sc.painting.size();
  const cv::Mat painted = outline_mask(s.outline, {}, size);
  const cv::Mat g0 = grey(r.render(0));
  const cv::Mat gp = grey(sc.painting);
  const double boat_grey = cv::mean(gp, painted)[0];
  cv::Mat d;
  cv::absdiff(g0, gp, d);
  const double at_place = cv::mean(d, painted)[0];
  // At 2 s (60 frames) the boat has moved 90 px down its path.
  const BoatPose pose = sc.boat_poses(60)[0];
  EXPECT_NEAR(pose.offset.x, 0, 1e-6);
  EXPECT_NEAR(pose.offset.y, 90, 0.5);
  const cv::Mat g60 = grey(r.render(60));
  const cv::Mat moved = outline_mask(s.outline, pose.offset, size);
  cv::Mat boat_there;
  cv::absdiff(g60(cv::boundingRect(moved)), gp(cv::boundingRect(painted)), boat_there);
  const double moved_diff = cv::mean(boat_there, painted(cv::boundingRect(painted)))[0];
  const double place_then = cv::mean(g60, painted)[0];
  std::printf(
      "boat: frame 0 vs painting on the boat %.2f grey levels; at 2 s the boat 90 px on differs by "
      "%.2f; its painted place went from %.1f to %.1f\n",
      at_place, moved_diff, boat_grey, place_then);
  EXPECT_LT(at_place, 4.0);
  EXPECT_LT(moved_diff, 6.0);
  EXPECT_GT(place_then, boat_grey + 60);
}

TEST(Boat, TheStrokesPartAroundIt) {
  const BoatScene s = make_boat_scene();
  auto& sc = *s.animation;
  HeadlessGlContext gl(sc.painting.cols, sc.painting.rows);
  gl.bind();
  const StrokeRenderer strokes(sc.painting, sc.background, sc.obstacles);
  const Rect all{0, 0, sc.painting.cols, sc.painting.rows};
  const cv::Mat region = sc.region;
  double near_with = 0, near_without = 0, total_with = 0, total_without = 0, band_with = 0,
         band_without = 0;
  for (int f = 30; f <= 120; f += 6) {
    const BoatPose pose = sc.boat_poses(f)[0];
    // Where the boat is (inside its outline).
    const cv::Mat under = outline_mask(s.outline, pose.offset, sc.painting.size());
    cv::Mat band;
    cv::dilate(under, band, cv::Mat(), {-1, -1}, 14);
    band.setTo(0, under);
    // The water with the wake, and the same strokes where the steady field has them.
    strokes.draw(sc.meshes(f), all);
    const cv::Mat with = gl.read_pixels();
    std::vector<StrokeMesh> still;
    for (std::size_t k = 0; k < sc.strokes.strokes.size(); ++k)
      if (!sc.timeline->animated(static_cast<int>(k)) && !sc.ribbons[k].triangles.empty())
        still.push_back(painted_mesh(sc.ribbons[k]));
    for (const auto& in : sc.timeline->at(f))
      still.push_back(instance_mesh(sc.strokes.strokes[in.stroke], sc.ribbons[in.stroke], in));
    strokes.draw(still, all);
    const cv::Mat without = gl.read_pixels();
    near_with += ink(with, sc.background, under);
    band_with += ink(with, sc.background, band);
    band_without += ink(without, sc.background, band);
    near_without += ink(without, sc.background, under);
    total_with += ink(with, sc.background, region);
    total_without += ink(without, sc.background, region);
  }
  std::printf(
      "ink under the boat, frames 30..120: %.1f with its wake, %.1f without; in a 14 px band "
      "round it %.1f vs %.1f; in the whole region %.0f vs %.0f\n",
      near_with, near_without, band_with, band_without, total_with, total_without);
  EXPECT_GT(near_without, 20.0);                      // strokes do cross its way
  EXPECT_LT(near_with, 0.5 * near_without);           // well under half is left under the boat
  EXPECT_GT(band_with, 0.8 * band_without);           // moved aside, not swallowed
  EXPECT_NEAR(total_with / total_without, 1.0, 0.1);  // parted, not removed
}

TEST(Boat, AShotShowsItWhereItHasMoved) {
  const BoatScene s = make_boat_scene();
  SceneOptions so;
  const Scene scene = pipeline::project_scene(s.project, s.file, so);
  ASSERT_TRUE(scene.objects[0].moving);
  const SceneCamera cam = camera_from(default_camera(scene, so));
  const int W = 800, H = 600;
  const double u = so.units_per_pixel;
  const double dist = cam.position[2] - cam.target[2];
  const double scale = H / (2 * dist * std::tan(0.5 * cam.fov_deg * M_PI / 180) / u);
  const cv::Mat gp = grey(scene.painting);
  // The boat stands 2 px in front of the painting: the frontal camera's
  // scale there differs by 2 / dist px, below half a pixel here.
  auto mean_at = [&](const cv::Mat& shot, const Vec2& shift) {
    double sum = 0;
    int n = 0;
    const cv::Mat m = outline_mask(s.outline, {}, gp.size());
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) {
        if (!m.at<uchar>(y, x)) continue;
        const double sx = W / 2.0 + (x + shift.x + 0.5 - gp.cols / 2.0) * scale;
        const double sy = H / 2.0 + (y + shift.y + 0.5 - gp.rows / 2.0) * scale;
        sum += shot.at<uchar>(cvRound(sy - 0.5), cvRound(sx - 0.5));
        ++n;
      }
    return sum / n;
  };
  const cv::Mat shot0 = grey(pipeline::render_shot(scene, s.animation.get(), so, cam, 0, W, H));
  const cv::Mat shot60 = grey(pipeline::render_shot(scene, s.animation.get(), so, cam, 60, W, H));
  const double boat = cv::mean(gp, outline_mask(s.outline, {}, gp.size()))[0];
  const double at0 = mean_at(shot0, {}), moved = mean_at(shot60, {0, 90}),
               left = mean_at(shot60, {});
  std::printf(
      "shot: boat %.1f grey; at frame 0 its place %.1f; at frame 60 90 px on %.1f, its place "
      "%.1f\n",
      boat, at0, moved, left);
  EXPECT_NEAR(at0, boat, 8.0);
  EXPECT_NEAR(moved, boat, 8.0);
  EXPECT_GT(left, boat + 60);
}

TEST(Boat, ALoopWithABoatLeadsBackIntoTheFirstFrame) {
  // In a loop the boat wraps round its open path (fading out and in) a whole
  // number of times, and its wake is warmed up, so the last frame leads into
  // the first no more abruptly than any frame into the next.
  const BoatScene s = make_boat_scene(240);
  const auto& sc = *s.animation;
  pipeline::FrameRenderer r(sc, sc.painting.cols, sc.painting.rows);
  cv::Mat first, prev;
  double largest = 0, mid = 0;
  for (int f = 0; f < 240; ++f) {
    cv::Mat g;
    grey(r.render(f)).convertTo(g, CV_32F);
    if (f == 0) first = g;
    if (f == 120) mid = cv::mean(cv::abs(g - first), sc.region)[0];
    if (!prev.empty()) largest = std::max(largest, cv::mean(cv::abs(g - prev), sc.region)[0]);
    prev = g;
  }
  const double jump = cv::mean(cv::abs(first - prev), sc.region)[0];
  std::printf(
      "boat loop of 240 frames: last -> first %.3f grey levels, largest neighbour step %.3f\n",
      jump, largest);
  // A frozen animation would pass the check above: the boat and water must move.
  std::printf("boat loop: frame 120 vs frame 0 %.3f grey levels\n", mid);
  EXPECT_GT(mid, 0.1);
  EXPECT_GT(largest, 0.01);
  EXPECT_LE(jump, largest);
}

}  // namespace
}  // namespace inkflow
