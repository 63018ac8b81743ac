// Ink / paper segmentation by hysteresis on the ink density map (TVCG 2016 Sec. 4.2).
#pragma once

#include <opencv2/core.hpp>

#include "core/options_schema.h"

namespace inkflow {

struct InkSegmentationOptions {
  double low = 0.0;   ///< grow threshold on density; 0 = automatic: 4 noise within [0.12, 0.25]
  double high = 0.0;  ///< seed threshold on density; 0 = automatic: 8 noise within [0.24, 0.4]
  double smooth_sigma =
      0.9;            ///< extra smoothing before thresholding, bridges dry-brush streaks, pixels
  int min_area = 10;  ///< smaller components are dropped, pixels
  int max_hole_area = 24;  ///< enclosed paper holes up to this size are filled, pixels

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("low", low,
      {"", Range::from_below(0, 1),
       "grow threshold on density; 0 = automatic (4 noise within [0.12, 0.25])"});
    v("high", high,
      {"", Range::from_below(0, 1),
       "seed threshold on density; 0 = automatic (8 noise within [0.24, 0.4])"});
    v("smooth_sigma", smooth_sigma,
      {"px", Range::between(0, 20),
       "extra smoothing before thresholding, bridges dry-brush streaks"});
    v("min_area", min_area, {"px^2", Range::at_least(0), "smaller ink components are dropped"});
    v("max_hole_area", max_hole_area,
      {"px^2", Range::at_least(0), "enclosed paper holes up to this size are filled"});
  }
};

struct InkSegmentation {
  cv::Mat mask;  ///< CV_8UC1, 255 = ink
  double low = 0.0;
  double high = 0.0;
};

/// Segments ink: pixels above `low` connected to a pixel above `high`, small
/// holes (dry-brush streaks) filled, specks removed. density is CV_32F in [0, 1];
/// noise is its robust paper noise level (from compute_ink_density).
InkSegmentation segment_ink(const cv::Mat& density, double noise,
                            const InkSegmentationOptions& options = {});

}  // namespace inkflow
