// Paper-tone estimation: lighting and stains are paper; rocks and strokes are ink.
#include "stroke_extraction/ink_density.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "stroke_extraction/ink_segmentation.h"

namespace inkflow {
namespace {

TEST(InkDensity, UnevenLightingIsPaper) {
  cv::Mat img(300, 400, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double l = 1.0 - 0.35 * x / img.cols - 0.1 * y / img.rows;
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(195 * l), cv::saturate_cast<uchar>(218 * l),
                    cv::saturate_cast<uchar>(232 * l));
    }
  const InkDensity d = compute_ink_density(img);
  double mx = 0;
  cv::minMaxLoc(d.density, nullptr, &mx);
  EXPECT_LT(mx, 0.06);
  EXPECT_EQ(cv::countNonZero(segment_ink(d.density, d.noise).mask), 0);
}

TEST(InkDensity, LargeDarkMassStaysInk) {
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(200, 220, 230));
  cv::circle(img, {200, 150}, 60, cv::Scalar(60, 60, 60), cv::FILLED);
  cv::line(img, {20, 40}, {380, 40}, cv::Scalar(40, 40, 40), 3);
  const InkDensity d = compute_ink_density(img);
  // Density relative to paper: (230*0.4+220*0.35+200*0.25 - 60) / (that) ~ 0.72.
  EXPECT_GT(d.density.at<float>(150, 200), 0.65);
  EXPECT_GT(d.density.at<float>(40, 200), 0.7);
  EXPECT_LT(d.density.at<float>(250, 50), 0.03);
}

}  // namespace
}  // namespace inkflow
