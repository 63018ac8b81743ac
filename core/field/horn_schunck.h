// Horn–Schunck optical flow (Horn & Schunck 1981; the painterly animation
// papers' field for non-fluid regions): the flow (u, v) minimising
// ∫ (I_x u + I_y v + I_t)² + α² (|∇u|² + |∇v|²), solved by the classic
// Jacobi iteration u = ū - I_x (I_x ū + I_y v̄ + I_t) / (α² + I_x² + I_y²),
// coarse to fine over an image pyramid, the second image warped by the
// current flow at every level (the data term linearised round it), so
// motions of several pixels are recovered.
#pragma once

#include <opencv2/core.hpp>

#include "core/options_schema.h"

namespace inkflow {

struct HornSchunckOptions {
  double alpha = 12.0;  ///< α, smoothness weight, grey levels (images 0..255)
  int iterations = 80;  ///< Jacobi iterations per warp
  int warps = 3;        ///< re-linearisations per level
  int levels = 4;       ///< pyramid levels (halving each), at most
  double sigma = 1.0;   ///< Gaussian pre-blur of both images, px (0 = none)

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("alpha", alpha, {"grey", Range::above(0), "smoothness weight alpha"});
    v("iterations", iterations, {"", Range::between(1, 10000), "Jacobi iterations per warp"});
    v("warps", warps, {"", Range::between(1, 100), "re-linearisations per pyramid level"});
    v("levels", levels, {"", Range::between(1, 12), "pyramid levels at most"});
    v("sigma", sigma, {"px", Range::between(0, 20), "Gaussian pre-blur of both images"});
  }
};

/// The flow from a to b: CV_32FC2 of their size, (u, v) in pixels per frame
/// such that a(x) ≈ b(x + (u, v)). a, b: CV_8UC1, CV_8UC3 (taken grey) or
/// CV_32FC1 (0..255), the same size.
cv::Mat horn_schunck_flow(const cv::Mat& a, const cv::Mat& b,
                          const HornSchunckOptions& options = {});

}  // namespace inkflow
