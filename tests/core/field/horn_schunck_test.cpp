// Horn–Schunck optical flow (issue 16): a known translation and a known
// rotation of a textured image are recovered within 0.1 px mean end-point
// error away from the border.
#include "core/field/horn_schunck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace inkflow {
namespace {

/// Smooth random texture, 0..255, 320 x 240.
cv::Mat texture() {
  cv::Mat n(240, 320, CV_32F);
  cv::theRNG().state = 21;
  cv::randu(n, 0, 255);
  cv::Mat a, b;
  cv::GaussianBlur(n, a, {0, 0}, 2.0);
  cv::GaussianBlur(n, b, {0, 0}, 6.0);
  cv::Mat t = a + 2 * b;
  cv::normalize(t, t, 0, 255, cv::NORM_MINMAX);
  return t;
}

/// Mean |flow - truth| over the interior (a 24 px border left out).
double epe(const cv::Mat& flow, const cv::Mat& affine /* 2x3: b(x) = a(M^-1 x) */) {
  double sum = 0;
  int n = 0;
  for (int y = 24; y < flow.rows - 24; ++y)
    for (int x = 24; x < flow.cols - 24; ++x) {
      // a(x) = b(M x): the flow at x is M x - x.
      const double tx =
          affine.at<double>(0, 0) * x + affine.at<double>(0, 1) * y + affine.at<double>(0, 2) - x;
      const double ty =
          affine.at<double>(1, 0) * x + affine.at<double>(1, 1) * y + affine.at<double>(1, 2) - y;
      const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
      sum += std::hypot(f[0] - tx, f[1] - ty), ++n;
    }
  return sum / n;
}

TEST(HornSchunck, RecoversATranslationAndARotation) {
  const cv::Mat a = texture();
  // b = a moved by M: b(M x) = a(x).
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 2.3, 0, 1, -1.7);
  const cv::Mat rot = cv::getRotationMatrix2D({160, 120}, 3.0, 1.0);
  double err[2];
  int k = 0;
  for (const cv::Mat& m : {shift, rot}) {
    cv::Mat b;
    cv::warpAffine(a, b, m, a.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    const cv::Mat flow = horn_schunck_flow(a, b);
    err[k++] = epe(flow, m);
  }
  std::printf(
      "Horn-Schunck mean end-point error: translation (2.3, -1.7) %.3f px, rotation 3 deg "
      "%.3f px\n",
      err[0], err[1]);
  EXPECT_LE(err[0], 0.1);
  EXPECT_LE(err[1], 0.1);
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

double mean_epe(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d = a - b, ch[2], mag;
  cv::split(d, ch);
  cv::magnitude(ch[0], ch[1], mag);
  return cv::mean(mag)[0];
}

// The Middlebury RubberWhale pair (Debian's opencv-doc): Horn-Schunck's flow
// against OpenCV's Farneback and DIS flows, the figure the README reports.
TEST(HornSchunck, RubberWhaleAgainstFarnebackAndDis) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  const cv::Mat a = cv::imread(dir + "rubberwhale1.png", cv::IMREAD_GRAYSCALE);
  const cv::Mat b = cv::imread(dir + "rubberwhale2.png", cv::IMREAD_GRAYSCALE);
  if (a.empty() || b.empty()) GTEST_SKIP() << "opencv-doc's RubberWhale pair is not installed";
  const cv::Mat hs = horn_schunck_flow(a, b);
  cv::Mat fb, dis;
  cv::calcOpticalFlowFarneback(a, b, fb, 0.5, 4, 15, 5, 7, 1.5, 0);
  cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM)->calc(a, b, dis);
  cv::Mat ch[2], mag;
  cv::split(dis, ch);
  cv::magnitude(ch[0], ch[1], mag);
  const double hs_fb = mean_epe(hs, fb), hs_dis = mean_epe(hs, dis), fb_dis = mean_epe(fb, dis);
  std::printf(
      "RubberWhale %dx%d: mean end-point difference Horn-Schunck vs Farneback %.3f px, vs "
      "DIS %.3f px (Farneback vs DIS %.3f px; DIS mean speed %.3f px)\n",
      a.cols, a.rows, hs_fb, hs_dis, fb_dis, cv::mean(mag)[0]);
  // The same motion: as close to either as the two are to each other, or
  // nearly, and far below the motion itself.
  EXPECT_LT(hs_dis, 2.0 * fb_dis + 0.1);
  EXPECT_LT(hs_fb, 2.0 * fb_dis + 0.1);
}

}  // namespace
}  // namespace inkflow
