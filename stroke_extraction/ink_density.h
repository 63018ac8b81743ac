// Ink density from a scan: estimate the paper tone (uneven lighting, stains,
// yellowed paper) and express every pixel's darkness relative to it.
// TVCG 2016 Sec. 4.2 (segmenting strokes from the painting).
#pragma once

#include <opencv2/core.hpp>

#include "core/options_schema.h"

namespace inkflow {

struct InkDensityOptions {
  int block = 32;                 ///< background block size, pixels
  double paper_percentile = 0.9;  ///< brightness percentile taken as a block's paper tone
  double paper_tolerance =
      0.9;  ///< a block is paper when >= this fraction of its brightest neighbour
  double denoise_sigma =
      0.0;  ///< Gaussian pre-filter of the density map, pixels (segmentation smooths on its own)

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("block", block, {"px", Range::between(4, 4096), "background block size"});
    v("paper_percentile", paper_percentile,
      {"", Range::between(0, 1), "brightness percentile taken as a block's paper tone"});
    v("paper_tolerance", paper_tolerance,
      {"", Range::between(0, 1),
       "a block is paper when at least this fraction of its brightest neighbour"});
    v("denoise_sigma", denoise_sigma,
      {"px", Range::between(0, 20), "Gaussian pre-filter of the density map (0 = none)"});
  }
};

struct InkDensity {
  cv::Mat density;     ///< CV_32F, 0 = paper, 1 = black, same size as the input
  cv::Mat background;  ///< CV_32F estimated paper brightness (0..255 grey)
  double noise = 0.0;  ///< robust standard deviation of density over the paper
};

/// Computes the ink density map of a CV_8UC3 (BGR) or CV_8UC1 scan.
/// Paper blocks are found as the brightest percentile of each block that is not
/// much darker than its brightest neighbours (so rocks and banks do not pass for
/// paper); ink-covered blocks are filled from the paper around them; the result
/// is smoothed and enlarged bicubically. density = (background - grey) / background.
InkDensity compute_ink_density(const cv::Mat& image, const InkDensityOptions& options = {});

/// Converts a BGR scan to the grey used for ink (weighted toward red, where
/// yellowed paper and stains differ least from clean paper). CV_32F 0..255.
cv::Mat ink_grey(const cv::Mat& image);

}  // namespace inkflow
