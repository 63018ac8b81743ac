// The shared stroke renderer: full ink in place gives back the painting, no
// ink gives the background, a moved stroke carries its ink, ink layers
// multiply, no ink lands in the keep-out mask, and a broken shader reports
// its info log.
#include "walkthrough/stroke_renderer.h"
#include "walkthrough/gl_utils.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/animation/background.h"
#include "core/error.h"
#include "walkthrough/headless_gl.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

namespace inkflow {
namespace {

struct Scene {
  cv::Mat painting, background;
  StrokeMesh mesh;
  Scene() {
    background = cv::Mat(120, 160, CV_8UC3, cv::Scalar(200, 220, 235));
    painting = background.clone();
    cv::rectangle(painting, cv::Rect(40, 50, 60, 10), cv::Scalar(60, 70, 80), cv::FILLED);
    // A quad mesh over the stroke (a little wider than its ink).
    const Vec2 v[4] = {{36, 46}, {104, 46}, {104, 64}, {36, 64}};
    for (const auto& p : v) {
      mesh.vertices.push_back(p);
      mesh.uv.push_back({p.x / 160, p.y / 120});
      mesh.alpha.push_back(1.f);
    }
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  }
};

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(StrokeRenderer, FullInkInPlaceIsThePaintingNoInkIsTheBackground) {
  const Scene sc;
  HeadlessGlContext ctx(160, 120);
  ctx.bind();
  StrokeRenderer r(sc.painting, sc.background);
  r.draw({sc.mesh}, {0, 0, 160, 120});
  EXPECT_LT(mean_abs_diff(ctx.read_pixels(), sc.painting), 0.5);
  StrokeMesh faded = sc.mesh;
  for (auto& a : faded.alpha) a = 0.f;
  r.draw({faded}, {0, 0, 160, 120});
  EXPECT_LT(mean_abs_diff(ctx.read_pixels(), sc.background), 0.5);
  // Half ink: half way (multiplicatively) between.
  for (auto& a : faded.alpha) a = 0.5f;
  r.draw({faded}, {0, 0, 160, 120});
  const cv::Vec3b mid = ctx.read_pixels().at<cv::Vec3b>(55, 70);
  EXPECT_NEAR(mid[0], 200 * (0.5 + 0.5 * 60.0 / 200), 2);
}

TEST(StrokeRenderer, AMovedStrokeCarriesItsInk) {
  const Scene sc;
  HeadlessGlContext ctx(160, 120);
  ctx.bind();
  StrokeRenderer r(sc.painting, sc.background);
  StrokeMesh moved = sc.mesh;
  for (auto& v : moved.vertices) v += Vec2(30, 40);
  r.draw({moved}, {0, 0, 160, 120});
  const cv::Mat img = ctx.read_pixels();
  EXPECT_NEAR(img.at<cv::Vec3b>(55 + 40, 70 + 30)[0], 60, 2);  // ink at the new place
  EXPECT_NEAR(img.at<cv::Vec3b>(55, 70)[0], 200, 2);           // background at the old one
}

// A clipped draw (FrameRenderer draws only its regions' box) gives the same
// pixels inside the clip and leaves the rest as it was, with the background
// copied 1:1 (a blit) and drawn scaled (a textured quad).
TEST(StrokeRenderer, AClippedDrawIsTheSameInsideTheClipAndLeavesTheRest) {
  const Scene sc;
  StrokeMesh moved = sc.mesh;
  for (auto& v : moved.vertices) v += Vec2(10, 25);  // across the clip's edge
  for (const cv::Size size : {cv::Size(160, 120), cv::Size(80, 60)}) {
    HeadlessGlContext ctx(size.width, size.height);
    ctx.bind();
    glViewport(0, 0, size.width, size.height);
    StrokeRenderer r(sc.painting, sc.background);
    r.draw({moved}, {0, 0, 160, 120});
    const cv::Mat whole = ctx.read_pixels();
    glClearColor(1, 0, 1, 1);  // magenta: what the framebuffer held before
    glClear(GL_COLOR_BUFFER_BIT);
    const cv::Rect clip(size.width / 8, size.height / 2, size.width / 2, size.height / 3);
    r.draw({moved}, {0, 0, 160, 120}, clip);
    const cv::Mat clipped = ctx.read_pixels();
    EXPECT_EQ(cv::norm(clipped(clip), whole(clip), cv::NORM_INF), 0) << size;
    cv::Mat outside(size, CV_8U, cv::Scalar(255));
    outside(clip).setTo(0);
    cv::Mat magenta;
    cv::inRange(clipped, cv::Scalar(255, 0, 255), cv::Scalar(255, 0, 255), magenta);
    EXPECT_EQ(cv::countNonZero(magenta & outside), cv::countNonZero(outside)) << size;
    EXPECT_EQ(cv::countNonZero(magenta & ~outside), 0) << size;
    // The stroke's ink is inside the clip: the test sees ink, not only paper.
    EXPECT_LT(cv::mean(whole(clip))[0], cv::mean(sc.background)[0] - 5) << size;
  }
}

TEST(StrokeRenderer, OverlappingInkLayersMultiply) {
  const Scene sc;
  HeadlessGlContext ctx(160, 120);
  ctx.bind();
  StrokeRenderer r(sc.painting, sc.background);
  r.draw({sc.mesh, sc.mesh}, {0, 0, 160, 120});  // the same stroke twice
  const cv::Mat img = ctx.read_pixels();
  // Two layers: background x ratio^2 (ratio = 60 / 200 in blue).
  EXPECT_NEAR(img.at<cv::Vec3b>(55, 70)[0], 200 * 0.3 * 0.3, 2);
  EXPECT_NEAR(img.at<cv::Vec3b>(10, 10)[0], 200, 1);  // no ink outside the meshes
  // Two half-ink layers darken less than one full layer, more than one half.
  StrokeMesh half = sc.mesh;
  for (auto& a : half.alpha) a = 0.5f;
  r.draw({half, half}, {0, 0, 160, 120});
  const double two_halves = ctx.read_pixels().at<cv::Vec3b>(55, 70)[0];
  EXPECT_NEAR(two_halves, 200 * 0.65 * 0.65, 2);
}

TEST(StrokeRenderer, NoInkInsideTheKeepOutMask) {
  const Scene sc;
  HeadlessGlContext ctx(160, 120);
  ctx.bind();
  cv::Mat keep_out = cv::Mat::zeros(120, 160, CV_8U);
  keep_out(cv::Rect(70, 0, 90, 120)).setTo(255);  // the right part is an obstacle
  StrokeRenderer r(sc.painting, sc.background, keep_out);
  r.draw({sc.mesh}, {0, 0, 160, 120});
  const cv::Mat img = ctx.read_pixels();
  EXPECT_NEAR(img.at<cv::Vec3b>(55, 50)[0], 60, 2);   // ink left of the mask
  EXPECT_NEAR(img.at<cv::Vec3b>(55, 90)[0], 200, 2);  // none inside it
}

TEST(StrokeRenderer, ABrokenShaderThrowsWithItsInfoLog) {
  HeadlessGlContext ctx(16, 16);
  try {
    compile_gl_program("#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n",
                       "#version 330 core\nout vec4 c;\nvoid main() { c = undefined_thing; }\n",
                       "test shader");
    FAIL() << "compiled";
  } catch (const ProcessingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test shader"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

/// k strokes crossing one point, each a band of ink at its own angle, all
/// painted on one paper: their meshes overlap in the middle.
struct Crossing {
  cv::Mat painting, background;
  std::vector<StrokeMesh> meshes;
  std::vector<StrokeFlesh> flesh;
};

Crossing crossing(int k) {
  Crossing c;
  c.background = cv::Mat(160, 200, CV_8UC3, cv::Scalar(200, 220, 235));
  c.painting = c.background.clone();
  const Vec2 m{100, 80};
  for (int s = 0; s < k; ++s) {
    const double a = M_PI * s / k;
    const Vec2 d{std::cos(a), std::sin(a)}, n = perp(d);
    // Ink layers multiply on paper: each band darkens what is under it.
    cv::Mat band = cv::Mat::zeros(c.painting.size(), CV_8U);
    const cv::Point q[4] = {
        cv::Point(cvRound((m - d * 60 - n * 4).x), cvRound((m - d * 60 - n * 4).y)),
        cv::Point(cvRound((m + d * 60 - n * 4).x), cvRound((m + d * 60 - n * 4).y)),
        cv::Point(cvRound((m + d * 60 + n * 4).x), cvRound((m + d * 60 + n * 4).y)),
        cv::Point(cvRound((m - d * 60 + n * 4).x), cvRound((m - d * 60 + n * 4).y))};
    cv::fillConvexPoly(band, q, 4, cv::Scalar(255));
    cv::Mat dark;
    c.painting.convertTo(dark, CV_32FC3, 0.55);
    cv::Mat p;
    c.painting.convertTo(p, CV_32FC3);
    dark.copyTo(p, band);
    p.convertTo(c.painting, CV_8UC3);
    // Its mesh: a quad a little wider than the band.
    StrokeMesh mesh;
    StrokeFlesh fl;
    for (const Vec2& v :
         {m - d * 64 - n * 7, m + d * 64 - n * 7, m + d * 64 + n * 7, m - d * 64 + n * 7}) {
      mesh.vertices.push_back(v);
      mesh.uv.push_back({v.x / 200, v.y / 160});
      mesh.alpha.push_back(1.f);
      fl.vertices.push_back(v);
    }
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    fl.triangles = mesh.triangles;
    c.meshes.push_back(mesh);
    c.flesh.push_back(fl);
  }
  return c;
}

int max_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double mx = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &mx);
  return static_cast<int>(mx);
}

class OverlappingStrokes : public testing::TestWithParam<int> {};

TEST_P(OverlappingStrokes, InPlaceTheyGiveBackThePaintingOnce) {
  const int k = GetParam();
  const Crossing c = crossing(k);
  HeadlessGlContext ctx(200, 160);
  ctx.bind();
  const cv::Mat share = mesh_coverage(c.flesh, c.painting.size());
  double most = 0;
  cv::minMaxLoc(share, nullptr, &most);
  EXPECT_EQ(static_cast<int>(most), k);
  StrokeRenderer shared(c.painting, c.background, cv::Mat(), share);
  shared.draw(c.meshes, {0, 0, 200, 160});
  const int with_share = max_abs_diff(ctx.read_pixels(), c.painting);
  // Without the shares every stroke applies the whole darkening again.
  StrokeRenderer whole(c.painting, c.background);
  whole.draw(c.meshes, {0, 0, 200, 160});
  const int without = max_abs_diff(ctx.read_pixels(), c.painting);
  std::printf("%d strokes overlapping: frame 0 off by at most %d grey levels (%d without shares)\n",
              k, with_share, without);
  EXPECT_LE(with_share, 2 + k / 2);
  EXPECT_GT(without, 20);
}

INSTANTIATE_TEST_SUITE_P(Counts, OverlappingStrokes, testing::Values(2, 3, 5));

}  // namespace
}  // namespace inkflow
