// Paper-tone estimation: lighting and stains are paper; rocks and strokes are ink.
#include "stroke_extraction/ink_density.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "stroke_extraction/ink_segmentation.h"
#include "tests/real/real_set.h"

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

TEST(InkDensity, AMassWiderThanTheNeighbourhoodStaysInk) {
  // A dark mountain 560 x 480 px: blocks at its heart see only the mountain
  // within local_paper_radius (6 blocks, 192 px), yet they stay ink.
  cv::Mat img(700, 900, CV_8UC3, cv::Scalar(200, 220, 230));
  cv::rectangle(img, {170, 110}, {730, 590}, cv::Scalar(70, 70, 70), cv::FILLED);
  const InkDensity d = compute_ink_density(img);
  EXPECT_GT(d.density.at<float>(350, 450), 0.6);
  EXPECT_LT(d.density.at<float>(40, 40), 0.03);
}

/// Median density over a box of d (painting frame) for a crop taken from
/// row y0 down.
double median_density(const InkDensity& d, const cv::Rect& box, int y0) {
  std::vector<float> v;
  const cv::Mat m = d.density(box - cv::Point(0, y0));
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) v.push_back(m.at<float>(y, x));
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Wang Ximeng's lake: the silk darkens towards the crop's bottom-right corner.
// Taken from row 58 (the label's rectangle with its margin) or from row 0 (60
// px more: the spit above the lake), the lighting model (one quadratic over
// the area) bends differently and, from row 0, took the corner's blocks for
// ink-covered ones, filled them from the brighter silk round them and read
// the faint ripple net there as ink (density 0.094 -> 0.168). The
// neighbourhood's own paper keeps the corner paper whatever the crop.
TEST(InkDensity, AShadedCornerReadsTheSameWhateverTheCrop) {
  const test::RealPainting p = test::load_real_painting("wangximeng_lake");
  const cv::Rect corner(780, 470, 220, 130);
  auto at = [&](int y0, const InkDensityOptions& o) {
    const cv::Mat crop = p.painting(cv::Rect(0, y0, p.painting.cols, p.painting.rows - y0));
    return median_density(compute_ink_density(crop, o), corner, y0);
  };
  const InkDensityOptions defaults;
  const double tight = at(58, defaults), wide = at(0, defaults);
  InkDensityOptions model_only;
  model_only.local_paper_radius = 0;
  const double tight_model = at(58, model_only), wide_model = at(0, model_only);
  std::printf("corner density: from row 58 %.3f, from row 0 %.3f (model alone %.3f, %.3f)\n", tight,
              wide, tight_model, wide_model);
  EXPECT_NEAR(wide, tight, 0.015);
  EXPECT_GT(wide_model - tight_model, 0.05);  // what it was
}

/// A painting on paper grey 219 (ink_grey of 200, 220, 230): a dark blob of
/// density 0.58 (the scan's darkest ink, above the reference 0.56) and five pale strokes of density
/// 0.30; and the same painting re-levelled to 0.3 + 0.7 x (a flat scan).
struct TwoScans {
  cv::Mat full, flat;
  cv::Mat strokes;  ///< CV_8UC1, the pale strokes drawn
};

TwoScans two_scans() {
  TwoScans t;
  t.full = cv::Mat(300, 400, CV_8UC3, cv::Scalar(200, 220, 230));
  t.strokes = cv::Mat::zeros(t.full.size(), CV_8U);
  cv::circle(t.full, {330, 230}, 25, cv::Scalar(92, 92, 92), cv::FILLED);
  for (int k = 0; k < 5; ++k) {
    const cv::Point a(30, 40 + 40 * k), b(270, 55 + 40 * k);
    cv::line(t.full, a, b, cv::Scalar(153, 153, 153), 5);
    cv::line(t.strokes, a, b, 255, 5);
  }
  t.full.convertTo(t.flat, CV_8U, 0.7, 0.3 * 255);
  return t;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  const double u = cv::countNonZero(a | b);
  return u > 0 ? cv::countNonZero(a & b) / u : 0.0;
}

TEST(InkDensity, TheScansDarkestInkReadsItsLevels) {
  const TwoScans t = two_scans();
  const double full = scan_darkest_ink(t.full), flat = scan_darkest_ink(t.flat);
  // The blob's density, 1 - 92 / 219 = 0.580; re-levelled 1 - 140.9 / 229.8 = 0.387.
  EXPECT_NEAR(full, 0.580, 0.02);
  EXPECT_NEAR(flat, 0.387, 0.02);
  const InkDensityOptions o;
  EXPECT_EQ(contrast_gain(full, o), 1.0);
  EXPECT_NEAR(contrast_gain(flat, o), o.contrast_reference / flat, 1e-12);
  EXPECT_EQ(contrast_gain(0.1, o), 2.0);  // at most twice
  InkDensityOptions off;
  off.contrast_reference = 0;
  EXPECT_EQ(contrast_gain(flat, off), 1.0);
  // Reduced to fit a pixel budget, the darkest ink reads the same.
  EXPECT_NEAR(scan_darkest_ink(t.full, o, 3e4), full, 0.03);
}

// The flat scan's pale strokes fall under the segmentation's seed threshold
// (0.24: their density is 0.20 there); raised by the contrast gain, the ink
// found is the full scan's.
TEST(InkDensity, AFlatScansPaleStrokesAreFoundWithTheContrastGain) {
  const TwoScans t = two_scans();
  InkDensity full = compute_ink_density(t.full);
  apply_contrast_gain(full, contrast_gain(scan_darkest_ink(t.full), {}));
  const cv::Mat full_ink = segment_ink(full.density, full.noise).mask;
  InkDensity flat = compute_ink_density(t.flat);
  const cv::Mat flat_ink = segment_ink(flat.density, flat.noise).mask;
  const double gain = contrast_gain(scan_darkest_ink(t.flat), {});
  apply_contrast_gain(flat, gain);
  const cv::Mat raised_ink = segment_ink(flat.density, flat.noise).mask;
  const double a = iou(full_ink & t.strokes, t.strokes), b = iou(flat_ink & t.strokes, t.strokes),
               c = iou(raised_ink, full_ink);
  std::printf("strokes found: full %.3f, flat %.3f; flat raised (gain %.3f) vs full IoU %.3f\n", a,
              b, gain, c);
  EXPECT_GT(a, 0.9);
  EXPECT_LT(b, 0.1);
  EXPECT_GT(c, 0.9);
  // The density itself comes back within 5 % on the strokes' centres.
  EXPECT_NEAR(flat.density.at<float>(128, 150), full.density.at<float>(128, 150), 0.015);
}

}  // namespace
}  // namespace inkflow
