// Broad, soft-edged wash strokes (the bands of a lake drawn with a loaded,
// flattened brush): too thick for the medial axis to describe them, they are
// fitted as one stroke along the band's long axis (TVCG 2016 Sec. 4.2: thin
// lines and broad washes are both strokes, with their real widths).
#pragma once

#include <opencv2/core.hpp>

#include "core/options_schema.h"
#include "stroke_extraction/stroke_profile.h"

namespace inkflow {

struct WashStrokeOptions {
  double bin = 2.0;        ///< spacing of the centreline samples along the band, pixels
  double smoothing = 6.0;  ///< Gaussian smoothing of centre and width along the band, pixels

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("bin", bin, {"px", Range::above(0), "spacing of the centreline samples along the band"});
    v("smoothing", smoothing,
      {"px", Range::at_least(0), "Gaussian smoothing of centre and width along the band"});
  }
};

/// Fits one wash stroke to a band of ink.
/// band: CV_8UC1 mask (255 = the band's pixels); density: CV_32F ink density
/// (0 paper .. 1 black), same size and pixel frame (origin top-left, y down).
/// The centreline runs along the band's principal axis through the ink-weighted
/// middle of each cross-section; width per sample is the band's extent across
/// at half the cross-section's peak density (its pixels at or above half the
/// peak, per unit length); ink is the cross-section's
/// peak density; dry_brush_ratio the fraction of band pixels below half the
/// band's median density. Returns an empty profile for fewer than 2 samples.
StrokeProfile fit_wash_stroke(const cv::Mat& band, const cv::Mat& density,
                              const WashStrokeOptions& options = {});

}  // namespace inkflow
