// Poisson blending of stroke groups (issue 14, Sec. 6.2): against OpenCV's
// seamlessClone on the same source, target and mask, the gradient error
// inside Ω is no worse and the boundary holds the target; the strokes keep
// their ink relative to the new paper; mixed gradients keep the target's grain.
#include "core/transfer/poisson_blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace inkflow {
namespace {

/// Mean |grad a - grad b| over the 4-neighbour edges with both ends in omega, per channel.
double gradient_error(const cv::Mat& a, const cv::Mat& b, const cv::Mat& omega) {
  double sum = 0;
  long n = 0;
  const int C = a.channels();
  for (int y = 1; y + 1 < a.rows; ++y)
    for (int x = 1; x + 1 < a.cols; ++x) {
      if (!omega.at<uchar>(y, x)) continue;
      for (const auto& [qx, qy] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (!omega.at<uchar>(qy, qx)) continue;
        for (int c = 0; c < C; ++c) {
          const double ga = a.ptr<uchar>(y)[x * C + c] - a.ptr<uchar>(qy)[qx * C + c];
          const double gb = b.ptr<uchar>(y)[x * C + c] - b.ptr<uchar>(qy)[qx * C + c];
          sum += std::abs(ga - gb), ++n;
        }
      }
    }
  return n ? sum / n : 0;
}

struct Case {
  cv::Mat source, target, omega;
};

/// Dark wavy strokes on white paper (the source) and a warm, unevenly lit
/// silk (the target), both 320 x 240.
Case make_case() {
  Case c;
  c.source = cv::Mat(240, 320, CV_8UC3, cv::Scalar(246, 246, 246));
  cv::Mat strokes = cv::Mat::zeros(240, 320, CV_8U);
  for (int k = 0; k < 5; ++k) {
    std::vector<cv::Point> pts;
    for (int x = 40; x <= 280; x += 4)
      pts.emplace_back(x, static_cast<int>(60 + 30 * k + 6 * std::sin(x / 17.0 + k)));
    cv::polylines(c.source, pts, false, cv::Scalar(70, 75, 80), 3 + k % 2, cv::LINE_AA);
    cv::polylines(strokes, pts, false, cv::Scalar(255), 5 + k % 2, cv::LINE_8);
  }
  c.target = cv::Mat(240, 320, CV_8UC3);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      c.target.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(150 + x / 16), static_cast<uchar>(180 + y / 24),
                    static_cast<uchar>(205 + x / 40));
  c.omega = group_mask(strokes, 6);
  cv::dilate(c.omega, c.omega, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  return c;
}

TEST(PoissonBlend, MatchesTheSourceGradientsBetterThanSeamlessCloneAndHoldsTheBoundary) {
  const Case c = make_case();
  PoissonBlendReport rep;
  PoissonBlendOptions same;  // the equation seamlessClone solves: each channel its own gradient
  same.guide = "channels";
  same.darken_only = false;
  const cv::Mat ours = poisson_blend(c.source, c.target, c.omega, same, &rep);
  // seamlessClone on the same mask: the source's mask's bounding box centre.
  const cv::Rect box = cv::boundingRect(c.omega);
  // (OpenCV puts the mask box's top-left at p - (w / 2, h / 2): the source lands unmoved.)
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  cv::Mat theirs;
  cv::seamlessClone(c.source, c.target, c.omega, centre, theirs, cv::NORMAL_CLONE);
  const double g_ours = gradient_error(ours, c.source, c.omega);
  const double g_theirs = gradient_error(theirs, c.source, c.omega);
  // The boundary ring just inside Ω against the target, and every pixel outside Ω.
  const cv::Mat ring = mask_boundary(~c.omega);  // Ω's pixels next to ∂Ω
  cv::Mat d_ours, d_theirs;
  cv::absdiff(ours, c.target, d_ours);
  cv::absdiff(theirs, c.target, d_theirs);
  const cv::Mat outside = c.omega == 0;
  const double out_ours = cv::norm(d_ours, cv::NORM_INF, outside);
  const double b_ours = cv::mean(d_ours, mask_boundary(c.omega))[0];
  const double b_theirs = cv::mean(d_theirs, mask_boundary(c.omega))[0];
  std::printf(
      "Poisson blend (%d unknowns, %d CG iterations): gradient error in Ω %.3f (seamlessClone "
      "%.3f), on ∂Ω %.3f grey (seamlessClone %.3f), outside Ω changed at most %.0f\n",
      rep.unknowns, rep.iterations, g_ours, g_theirs, b_ours, b_theirs, out_ours);
  EXPECT_LE(g_ours, g_theirs + 1e-9);
  EXPECT_LE(b_ours, 1.0);
  EXPECT_EQ(out_ours, 0);
  // Next to ∂Ω inside Ω the result leads into the target's paper: within a
  // few grey of it (the source's gradient there is the paper's, flat).
  EXPECT_LT(cv::mean(d_ours, ring)[0], 6.0);
  // The strokes keep their ink against the new paper: ink mass (paper - I,
  // summed in Ω, grey) within 15 % of the source's against its own paper.
  cv::Mat gs, gt, go;
  cv::cvtColor(c.source, gs, cv::COLOR_BGR2GRAY);
  cv::cvtColor(c.target, gt, cv::COLOR_BGR2GRAY);
  cv::cvtColor(ours, go, cv::COLOR_BGR2GRAY);
  cv::Mat src_ink, out_ink;
  cv::subtract(cv::Scalar(246), gs, src_ink, c.omega, CV_32F);
  cv::subtract(gt, go, out_ink, c.omega, CV_32F);
  const double a = cv::sum(src_ink)[0], b = cv::sum(out_ink)[0];
  std::printf("ink mass in Ω: source %.0f, blended %.0f (%.1f %%)\n", a, b, 100 * b / a);
  EXPECT_NEAR(b / a, 1.0, 0.15);
}

TEST(PoissonBlend, TheLuminanceGuideDarkensTheTargetsOwnPaperColour) {
  // Blue-grey ink on grey paper into a warm silk: the ink must take the
  // silk's hue (each channel darkened by the same ratio) and keep its
  // darkness relative to the paper.
  Case c = make_case();
  c.source.setTo(cv::Scalar(236, 226, 220));
  cv::Mat strokes = cv::Mat::zeros(c.source.size(), CV_8U);
  for (int k = 0; k < 5; ++k) {
    std::vector<cv::Point> pts;
    for (int x = 40; x <= 280; x += 4)
      pts.emplace_back(x, static_cast<int>(60 + 30 * k + 6 * std::sin(x / 17.0 + k)));
    cv::polylines(c.source, pts, false, cv::Scalar(120, 96, 80), 5, cv::LINE_8);
  }
  PoissonBlendReport rep;
  const cv::Mat out = poisson_blend(c.source, c.target, c.omega, {}, &rep);
  // Relative darkness per channel at the ink's cores: 1 - out_c / target_c.
  cv::Mat core;
  {
    cv::Mat g;
    cv::cvtColor(c.source, g, cv::COLOR_BGR2GRAY);
    core = (g < 110) & c.omega;
    cv::erode(core, core, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  }
  double dark[3] = {0, 0, 0}, src_dark = 0;
  int n = 0;
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      if (!core.at<uchar>(y, x)) continue;
      const cv::Vec3b o = out.at<cv::Vec3b>(y, x), t = c.target.at<cv::Vec3b>(y, x),
                      s = c.source.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch) dark[ch] += 1.0 - (o[ch] + 1.0) / (t[ch] + 1.0);
      const double ls = 0.114 * s[0] + 0.587 * s[1] + 0.299 * s[2];
      src_dark += 1.0 - (ls + 1.0) / (0.114 * 236 + 0.587 * 226 + 0.299 * 220 + 1.0);
      ++n;
    }
  ASSERT_GT(n, 500);
  for (double& d : dark) d /= n;
  src_dark /= n;
  std::printf(
      "luminance guide (%d CG iterations): ink darkens the silk's B,G,R by %.3f %.3f %.3f "
      "(source ink %.3f of its paper's luminance)\n",
      rep.iterations, dark[0], dark[1], dark[2], src_dark);
  for (double d : dark) {
    EXPECT_NEAR(d, src_dark, 0.04);  // one ratio for every channel: the silk's hue
  }
  // The channels guide keeps the source's blue ink instead: the channels'
  // ratios spread apart.
  PoissonBlendOptions channels;
  channels.guide = "channels";
  const cv::Mat kept = poisson_blend(c.source, c.target, c.omega, channels);
  double lo = 1, hi = 0;
  for (int ch = 0; ch < 3; ++ch) {
    double d = 0;
    for (int y = 0; y < kept.rows; ++y)
      for (int x = 0; x < kept.cols; ++x)
        if (core.at<uchar>(y, x))
          d +=
              1.0 - (kept.at<cv::Vec3b>(y, x)[ch] + 1.0) / (c.target.at<cv::Vec3b>(y, x)[ch] + 1.0);
    lo = std::min(lo, d / n), hi = std::max(hi, d / n);
  }
  const double spread =
      std::max({dark[0], dark[1], dark[2]}) - std::min({dark[0], dark[1], dark[2]});
  std::printf("spread of the channels' darkening: luminance %.4f, channels %.4f\n", spread,
              hi - lo);
  EXPECT_LT(spread, 0.01);
  EXPECT_GT(hi - lo, 0.04);
}

TEST(PoissonBlend, MixedGradientsKeepTheTargetsGrain) {
  Case c = make_case();
  cv::Mat grain(c.target.size(), CV_8UC3);
  cv::randn(grain, cv::Scalar::all(0), cv::Scalar::all(6));
  cv::add(c.target, grain, c.target, cv::noArray(), CV_8UC3);
  cv::Mat flat(c.source.size(), CV_8UC3, cv::Scalar(246, 246, 246));  // no strokes at all
  PoissonBlendOptions mixed, plain_options;
  mixed.mixed_gradients = true;
  mixed.darken_only = plain_options.darken_only = false;  // the grain goes both ways
  const cv::Mat plain = poisson_blend(flat, c.target, c.omega, plain_options);
  const cv::Mat kept = poisson_blend(flat, c.target, c.omega, mixed);
  auto energy = [&](const cv::Mat& m) {
    cv::Mat g, lap;
    cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
    cv::Laplacian(g, lap, CV_32F);
    cv::Mat inner;
    cv::erode(c.omega, inner, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::Scalar mean, sd;
    cv::meanStdDev(lap, mean, sd, inner);
    return sd[0];
  };
  std::printf("grain in Ω (Laplacian s.d.): target %.2f, plain %.2f, mixed %.2f\n",
              energy(c.target), energy(plain), energy(kept));
  EXPECT_LT(energy(plain), 0.3 * energy(c.target));  // plain guidance smooths it away
  EXPECT_GT(energy(kept), 0.7 * energy(c.target));
}

TEST(PoissonBlend, AnEmptyMaskChangesNothing) {
  const Case c = make_case();
  const cv::Mat none = cv::Mat::zeros(c.target.size(), CV_8U);
  EXPECT_EQ(cv::norm(poisson_blend(c.source, c.target, none), c.target, cv::NORM_INF), 0);
}

}  // namespace
}  // namespace inkflow
