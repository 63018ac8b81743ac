// inkflow paint (issue 15, "Measured"): with the defaults the strokes cover
// at least 97 % of the image; the painting is true to the source at a coarse
// scale (mean Lab dE after a sigma 4 blur <= 12) and not a copy (mean
// absolute difference at full scale >= 6); a stroke lands where its spine
// is, in its colour; the paint config's errors name the key and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/paint_pipeline.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/painterly/bristle_brush.h"
#include "walkthrough/brush_renderer.h"
#include "walkthrough/headless_gl.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

/// A photo-like test image: sky gradient, sun, hills, a house, noise.
cv::Mat photo() {
  cv::Mat img(360, 480, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(230 - y / 4), static_cast<uchar>(170 - y / 6),
                    static_cast<uchar>(90 + x / 10));
  cv::circle(img, {380, 70}, 34, cv::Scalar(80, 220, 250), cv::FILLED);
  std::vector<cv::Point> hill{{0, 220}, {120, 180}, {260, 210}, {480, 170}, {480, 360}, {0, 360}};
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{hill}, cv::Scalar(60, 140, 70));
  cv::rectangle(img, {150, 240}, {230, 310}, cv::Scalar(90, 120, 200), cv::FILLED);
  cv::Mat noise(img.size(), CV_8UC3);
  cv::theRNG().state = 5;
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(5));
  cv::add(img, noise, img, cv::noArray(), CV_8UC3);
  return img;
}

struct Fidelity {
  double coarse_de = 0, mad = 0;
};

Fidelity fidelity(const cv::Mat& painting, const cv::Mat& source) {
  Fidelity f;
  cv::Mat a, b, la, lb;
  cv::GaussianBlur(painting, a, {0, 0}, 4);
  cv::GaussianBlur(source, b, {0, 0}, 4);
  a.convertTo(a, CV_32F, 1.0 / 255);
  b.convertTo(b, CV_32F, 1.0 / 255);
  cv::cvtColor(a, la, cv::COLOR_BGR2Lab);
  cv::cvtColor(b, lb, cv::COLOR_BGR2Lab);
  cv::Mat d = la - lb, sq;
  cv::multiply(d, d, sq);
  std::vector<cv::Mat> ch;
  cv::split(sq, ch);
  cv::Mat de;
  cv::sqrt(ch[0] + ch[1] + ch[2], de);
  f.coarse_de = cv::mean(de)[0];
  cv::Mat diff;
  cv::absdiff(painting, source, diff);
  const cv::Scalar m = cv::mean(diff);
  f.mad = (m[0] + m[1] + m[2]) / 3;
  return f;
}

TEST(Paint, DefaultsCoverTheImageTrueToItAndNoCopy) {
  const cv::Mat img = photo();
  PaintConfig c;  // every default
  NullProgress np;
  const pipeline::PaintResult r = pipeline::paint_image(img, c, std::nullopt, np, true);
  if (std::getenv("INKFLOW_PAINT_DEBUG")) {
    write_image("/tmp/paint_defaults.png", r.painting);
    PaintConfig cc = c;
    cc.globals.canvas_r = 255, cc.globals.canvas_g = 0, cc.globals.canvas_b = 255;
    write_image("/tmp/paint_gaps.png", pipeline::paint_image(img, cc, std::nullopt, np).painting);
  }
  const Fidelity f = fidelity(r.painting, img);
  std::printf(
      "paint (defaults, 480x360): %d regions, %zu strokes; coverage %.2f %%; coarse Lab dE %.2f; "
      "full-scale MAD %.2f\n",
      r.regions.labels.count, r.strokes.size(), 100 * r.coverage, f.coarse_de, f.mad);
  EXPECT_GE(r.coverage, 0.97);
  EXPECT_LE(f.coarse_de, 12.0);
  EXPECT_GE(f.mad, 6.0);
}

TEST(Paint, TheStarryNightSampleIsTrueToItAndNoCopy) {
  const std::string dir = std::string(INKFLOW_SOURCE_DIR) + "/samples/starry_night";
  const cv::Mat img = read_image_bgr(dir + "/starry_night.jpg");
  const PaintConfig c = read_paint_config(dir + "/paint.json");
  NullProgress np;
  const pipeline::PaintResult r = pipeline::paint_image(img, c, std::nullopt, np, true);
  const Fidelity f = fidelity(r.painting, img);
  std::printf(
      "paint (Starry Night sample): %d regions, %zu strokes; coverage %.2f %%; coarse Lab dE "
      "%.2f; full-scale MAD %.2f\n",
      r.regions.labels.count, r.strokes.size(), 100 * r.coverage, f.coarse_de, f.mad);
  EXPECT_GE(r.coverage, 0.97);
  EXPECT_LE(f.coarse_de, 12.0);
  EXPECT_GE(f.mad, 6.0);
}

TEST(BrushRenderer, AStrokeLandsOnItsSpineInItsColour) {
  HeadlessGlContext gl(200, 100);
  gl.bind();
  BrushRenderer r(bristle_brushes(2, 1));
  BrushStroke s;
  s.width = 12;
  s.colour = cv::Vec3f(0.1f, 0.2f, 0.9f);  // BGR: red paint
  for (int x = 40; x <= 160; x += 4) s.spine.push_back({static_cast<double>(x), 50.0});
  r.draw({s}, {0, 0, 200, 100}, cv::Scalar(255, 255, 255));
  const cv::Mat img = gl.read_pixels();
  const cv::Vec3b mid = img.at<cv::Vec3b>(50, 80), off = img.at<cv::Vec3b>(20, 80);
  std::printf("brush stroke: spine pixel BGR %d %d %d, canvas %d %d %d\n", mid[0], mid[1], mid[2],
              off[0], off[1], off[2]);
  EXPECT_GT(mid[2], 150);  // red
  EXPECT_LT(mid[0], 120);
  EXPECT_EQ(off, cv::Vec3b(255, 255, 255));
  // With the source behind, the canvas is the source (no stroke over it).
  cv::Mat src(100, 200, CV_8UC3);
  cv::randu(src, cv::Scalar::all(0), cv::Scalar::all(255));
  r.draw({}, {0, 0, 200, 100}, cv::Scalar(255, 255, 255), src);
  EXPECT_LE(cv::norm(gl.read_pixels(), src, cv::NORM_INF), 1.0);
  // The coverage pass is white where the stroke is, black elsewhere.
  r.draw({s}, {0, 0, 200, 100}, cv::Scalar(255, 255, 255), cv::Mat(), true);
  const cv::Mat cov = gl.read_pixels();
  EXPECT_GT(cov.at<cv::Vec3b>(50, 80)[0], 128);
  EXPECT_EQ(cov.at<cv::Vec3b>(20, 80)[0], 0);
}

TEST(PaintConfig, ErrorsNameTheKeyAndTheLine) {
  const fs::path dir = fs::temp_directory_path() / "inkflow_paint_config";
  fs::create_directories(dir);
  auto expect_error = [&](const std::string& text, const std::string& want) {
    const std::string path = (dir / "paint.json").string();
    std::ofstream(path) << text;
    try {
      read_paint_config(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  expect_error("{\"inkflow_paint\": 1,\n \"default\": {\"strokez\": {}}}", "line 2");
  expect_error("{\"inkflow_paint\": 1,\n \"default\": {\"strokez\": {}}}", "strokez");
  expect_error("{\"inkflow_paint\": 1,\n \"regions\": [\n {\"id\": 1, \"field\": \"plaid\"}]}",
               "plaid");
  expect_error("{\"inkflow_paint\": 1,\n \"regions\": [\n {\"id\": 1, \"field\": \"plaid\"}]}",
               "line 3");
  expect_error("{\"inkflow_paint\": 1, \"cell\": -2}", "cell");
  expect_error("{\"inkflow_paint\": 1, \"regions\": [{\"field\": \"rbf\"}]}", "one of");
  expect_error("{\"paint\": 1}", "inkflow_paint");
  // An unknown region id and a seed off the image are named when painting.
  const std::string path = (dir / "ids.json").string();
  std::ofstream(path) << "{\"inkflow_paint\": 1, \"regions\": [{\"id\": 99}]}";
  const PaintConfig c = read_paint_config(path);
  NullProgress np;
  EXPECT_THROW(pipeline::paint_regions(photo(), c), InputError);
  std::ofstream(path) << "{\"inkflow_paint\": 1, \"regions\": [{\"seed\": [[900, 10]]}]}";
  EXPECT_THROW(pipeline::paint_regions(photo(), read_paint_config(path)), InputError);
}

}  // namespace
}  // namespace inkflow
