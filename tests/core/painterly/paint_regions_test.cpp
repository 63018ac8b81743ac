// Painterly regions (issue 15): mean-shift segments find a picture's colour
// areas with its speckles merged away; merges join any set of ids; a region
// grown from a seed stops at the cleaned Sobel edge round it.
#include "core/painterly/paint_regions.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/painterly/cleaned_sobel.h"

namespace inkflow {
namespace {

/// Sky blue above, green hill below, a yellow sun; noise and a few speckles.
cv::Mat scene() {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(200, 150, 90));
  cv::rectangle(img, {0, 150}, {319, 239}, cv::Scalar(60, 150, 70), cv::FILLED);
  cv::circle(img, {240, 60}, 30, cv::Scalar(60, 210, 240), cv::FILLED);
  cv::Mat noise(img.size(), CV_8UC3);
  cv::theRNG().state = 11;
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(6));
  cv::add(img, noise, img, cv::noArray(), CV_8UC3);
  for (int k = 0; k < 8; ++k)
    cv::circle(img, {20 + 35 * k, 100}, 2, cv::Scalar(0, 0, 255), cv::FILLED);
  return img;
}

TEST(PaintRegions, MeanShiftFindsTheColourAreasAndMergesSpeckles) {
  const cv::Mat img = scene();
  const RegionLabels r = mean_shift_regions(img);
  const int sky = r.labels.at<int>(20, 20), hill = r.labels.at<int>(200, 100),
            sun = r.labels.at<int>(60, 240);
  std::printf("mean-shift: %d regions (sky %d, hill %d, sun %d)\n", r.count, sky, hill, sun);
  EXPECT_EQ(r.count, 3);
  EXPECT_NE(sky, hill);
  EXPECT_NE(sky, sun);
  // The speckles went to the sky.
  EXPECT_EQ(r.labels.at<int>(100, 20), sky);
  // A merge joins sky and sun; an unknown id is named.
  const RegionLabels m = merge_regions(r, {{sky, sun}}, "paint.json: merge");
  EXPECT_EQ(m.count, 2);
  EXPECT_EQ(m.labels.at<int>(20, 20), m.labels.at<int>(60, 240));
  try {
    merge_regions(r, {{0, 7}}, "paint.json: merge");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no region 7"), std::string::npos);
  }
  const cv::Mat pic = region_picture(img, r);
  EXPECT_EQ(pic.size(), img.size());
}

TEST(PaintRegions, GrowingFromASeedStopsAtTheEdge) {
  const cv::Mat img = scene();
  const cv::Mat c = cleaned_sobel(img);
  const cv::Mat sun = grow_region(c, {{240, 60}}, 10, "seed");
  cv::Mat truth = cv::Mat::zeros(img.size(), CV_8U);
  cv::circle(truth, {240, 60}, 30, cv::Scalar(255), cv::FILLED);
  const double iou =
      cv::countNonZero(sun & truth) / static_cast<double>(cv::countNonZero(sun | truth));
  std::printf("grown sun: %d px, IoU with the disc %.2f\n", cv::countNonZero(sun), iou);
  EXPECT_GT(iou, 0.6);
  cv::Mat near;
  cv::dilate(truth, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {13, 13}));
  EXPECT_LE(cv::countNonZero(sun & ~near), 0.02 * cv::countNonZero(sun));  // no leak into the sky
  EXPECT_THROW(grow_region(c, {{400, 10}}, 10, "seed"), InputError);
}

}  // namespace
}  // namespace inkflow
