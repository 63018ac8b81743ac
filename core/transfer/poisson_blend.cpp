#include "core/transfer/poisson_blend.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

cv::Mat group_mask(const cv::Mat& strokes_mask, int radius) {
  INKFLOW_CHECK(strokes_mask.type() == CV_8UC1);
  cv::Mat m = strokes_mask != 0;
  if (radius > 0) {
    const cv::Mat disc =
        cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius + 1, 2 * radius + 1});
    cv::dilate(m, m, disc);
    cv::erode(m, m, disc);
  }
  return m;
}

cv::Mat mask_boundary(const cv::Mat& omega) {
  INKFLOW_CHECK(omega.type() == CV_8UC1);
  cv::Mat in = omega != 0, grown;
  cv::dilate(in, grown, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
  return grown & ~in;
}

cv::Mat poisson_blend(const cv::Mat& source, const cv::Mat& target, const cv::Mat& omega,
                      const PoissonBlendOptions& o, PoissonBlendReport* report) {
  INKFLOW_CHECK(source.size() == target.size() && source.type() == target.type());
  INKFLOW_CHECK(target.depth() == CV_8U && omega.type() == CV_8UC1 &&
                omega.size() == target.size());
  const int W = target.cols, H = target.rows, C = target.channels();
  // Unknowns: Ω's pixels off the image border (those on it belong to ∂Ω).
  std::vector<int> index(static_cast<std::size_t>(W) * H, -1);
  std::vector<int> pixel;
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x)
      if (omega.at<uchar>(y, x)) {
        index[static_cast<std::size_t>(y) * W + x] = static_cast<int>(pixel.size());
        pixel.push_back(y * W + x);
      }
  cv::Mat out = target.clone();
  PoissonBlendReport rep;
  rep.unknowns = static_cast<int>(pixel.size());
  if (pixel.empty()) {
    if (report) *report = rep;
    return out;
  }
  const int n = rep.unknowns;
  // The 5-point Laplacian with Dirichlet neighbours moved to the right side:
  // 4 I_p - sum_{q in Ω} I_q = sum_q v_pq + sum_{q in ∂Ω} I*_q.
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(n) * 5);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int k = 0; k < n; ++k) {
    const int x = pixel[k] % W, y = pixel[k] / W;
    trip.emplace_back(k, k, 4.0);
    for (int d = 0; d < 4; ++d) {
      const int q = index[static_cast<std::size_t>(y + dy[d]) * W + x + dx[d]];
      if (q >= 0) trip.emplace_back(k, q, -1.0);
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      cg;
  cg.setTolerance(o.tolerance);
  cg.setMaxIterations(o.max_iterations);
  cg.compute(A);
  if (cg.info() != Eigen::Success)
    throw ProcessingError("Poisson blend: the solver could not start");
  Eigen::VectorXd b(n), guess(n);
  // The guide and the boundary, per channel, as doubles: the values
  // themselves, or (luminance) the logarithms with every channel guided by
  // the source's log luminance.
  const bool luminance = o.guide == "luminance";
  INKFLOW_CHECK(luminance || o.guide == "channels");
  std::vector<cv::Mat> src_guide(C), tgt_value(C);
  {
    cv::Mat s64, t64, lum;
    source.convertTo(s64, CV_64F);
    target.convertTo(t64, CV_64F);
    std::vector<cv::Mat> sc, tc;
    cv::split(s64, sc);
    cv::split(t64, tc);
    if (luminance) {
      if (C == 3)
        lum = 0.114 * sc[0] + 0.587 * sc[1] + 0.299 * sc[2];  // BGR
      else
        lum = sc[0];
      cv::Mat l = lum + 1.0;
      cv::log(l, l);
      for (int c = 0; c < C; ++c) {
        src_guide[c] = l;
        cv::Mat t = tc[c] + 1.0;
        cv::log(t, t);
        tgt_value[c] = t;
      }
    } else {
      src_guide = sc;
      tgt_value = tc;
    }
  }
  for (int c = 0; c < C; ++c) {
    const cv::Mat& S = src_guide[c];
    const cv::Mat& T = tgt_value[c];
    auto s = [&](int x, int y) { return S.at<double>(y, x); };
    auto t = [&](int x, int y) { return T.at<double>(y, x); };
    for (int k = 0; k < n; ++k) {
      const int x = pixel[k] % W, y = pixel[k] / W;
      double rhs = 0;
      for (int d = 0; d < 4; ++d) {
        const int qx = x + dx[d], qy = y + dy[d];
        double v = s(x, y) - s(qx, qy);
        if (o.mixed_gradients) {
          const double vt = t(x, y) - t(qx, qy);
          if (std::abs(vt) > std::abs(v)) v = vt;
        }
        rhs += v;
        if (index[static_cast<std::size_t>(qy) * W + qx] < 0) rhs += t(qx, qy);
      }
      b[k] = rhs;
      guess[k] = luminance ? t(x, y) : s(x, y);
    }
    const Eigen::VectorXd I = cg.solveWithGuess(b, guess);
    rep.iterations = std::max(rep.iterations, static_cast<int>(cg.iterations()));
    rep.residual = std::max(rep.residual, cg.error());
    for (int k = 0; k < n; ++k) {
      const int x = pixel[k] % W, y = pixel[k] / W;
      double v = luminance ? std::exp(I[k]) - 1.0 : I[k];
      if (o.darken_only) v = std::min(v, static_cast<double>(target.ptr<uchar>(y)[x * C + c]));
      out.ptr<uchar>(y)[x * C + c] = cv::saturate_cast<uchar>(v);
    }
  }
  if (report) *report = rep;
  return out;
}

}  // namespace inkflow
