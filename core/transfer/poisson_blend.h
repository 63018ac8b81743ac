// Poisson blending of transferred stroke groups into a target painting (TVCG
// 2016 Sec. 6.2, after Pérez, Gangnet & Blake 2003): inside the group's mask
// Ω the result's Laplacian is the source's (the strokes keep their shapes and
// relative ink density), on its boundary ∂Ω it is the target (the paper tone
// and colour carry in), per colour channel; with mixed gradients the
// stronger of the source's and the target's gradient guides each edge.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/options_schema.h"

namespace inkflow {

struct PoissonBlendOptions {
  /// What guides the blend. "luminance" (the default): every channel is
  /// solved in the log domain, guided by the gradient of the source's log
  /// luminance, so ink darkens the target's own paper colour by the source's
  /// ratios (I_c = paper_c (1 - d)) and takes on its hue. "channels": each
  /// channel by its own source gradient (Pérez et al.; the source's ink hue
  /// is kept).
  std::string guide = "luminance";
  /// Guide each edge by the stronger of the source's and the target's
  /// gradient (keeps the target's own texture where the source is flat).
  bool mixed_gradients = false;
  /// Ink only darkens: no pixel of Ω ends lighter than the target there
  /// (the source's paper may be lighter between its strokes than round
  /// them; carried over, that shows as pale streaks on the new paper).
  bool darken_only = true;
  double tolerance = 1e-5;    ///< conjugate gradients stop at ||r|| <= tolerance * ||b||
  int max_iterations = 2000;  ///< conjugate-gradient iterations at most

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v.choice(
        "guide", guide, {"luminance", "channels"},
        {"",
         {},
         "luminance: log-luminance gradients, the ink takes the target's colour; channels: each "
         "channel's own"});
    v("mixed_gradients", mixed_gradients,
      {"", {}, "guide each edge by the stronger of the source's and the target's gradient"});
    v("darken_only", darken_only, {"", {}, "no pixel of Ω ends lighter than the target there"});
    v("tolerance", tolerance, {"", Range::above(0), "CG stops at ||r|| <= tolerance * ||b||"});
    v("max_iterations", max_iterations, {"", Range::between(1, 100000), "CG iterations at most"});
  }
};

/// The mask's closure (union of the stroke masks, closed by a dilation and an
/// erosion of radius pixels so thin strokes leave no seams between them).
/// masks: CV_8UC1, non-zero = a stroke's ink. Returns CV_8UC1, 255 = Ω.
cv::Mat group_mask(const cv::Mat& strokes_mask, int radius);

/// The pixels of Ω's boundary ∂Ω: outside Ω, 4-adjacent to it. CV_8UC1, 255 = ∂Ω.
cv::Mat mask_boundary(const cv::Mat& omega);

struct PoissonBlendReport {
  int iterations = 0;     ///< the largest over the channels
  double residual = 0.0;  ///< relative, the largest over the channels
  int unknowns = 0;       ///< pixels of Ω solved for
};

/// Blends source into target over omega. source, target: CV_8UC3 (or
/// CV_8UC1), the same size, in the target's pixel frame (the groups already
/// placed); omega: CV_8UC1 of that size, non-zero = Ω (pixels of Ω on the
/// image's border are kept as the target's: they are ∂Ω). Returns the
/// target with Ω solved (CV_8U, saturated); pixels outside Ω are the
/// target's exactly. report (optional) gets the solver's figures.
cv::Mat poisson_blend(const cv::Mat& source, const cv::Mat& target, const cv::Mat& omega,
                      const PoissonBlendOptions& options = {},
                      PoissonBlendReport* report = nullptr);

}  // namespace inkflow
