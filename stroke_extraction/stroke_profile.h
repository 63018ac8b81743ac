// Sub-pixel centreline, width and ink of a traced stroke from its ink profile
// across the skeleton (the medial-axis polyline with width per point of
// TVCG 2016 Sec. 4.2).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct StrokeProfileOptions {
  double smoothing = 2.0;  ///< Gaussian smoothing of the traced path along its length, pixels
  double max_shift = 1.5;  ///< largest centring move across the stroke, pixels
  double dip_tolerance =
      1.25;                 ///< dry-brush dips narrower than this do not end the profile, pixels
  int width_median = 7;     ///< median window for widths along the stroke, samples (1 px apart)
  bool extend_ends = true;  ///< walk the ends out to where the ink falls below half its density
  double spacing = 2.0;     ///< spacing of the output samples, pixels

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("smoothing", smoothing,
      {"px", Range::at_least(0), "Gaussian smoothing of the traced path along its length"});
    v("max_shift", max_shift,
      {"px", Range::at_least(0), "largest centring move across the stroke"});
    v("dip_tolerance", dip_tolerance,
      {"px", Range::at_least(0), "dry-brush dips narrower than this do not end the profile"});
    v("width_median", width_median,
      {"samples", Range::between(1, 101),
       "median window for widths along the stroke (samples 1 px apart)"});
    v("extend_ends", extend_ends,
      {"", {}, "walk the ends out to where the ink falls below half its density"});
    v("spacing", spacing, {"px", Range::above(0), "spacing of the output samples"});
  }
};

struct StrokeProfile {
  Polyline centre;             ///< painting pixels, spacing ~ options.spacing
  std::vector<double> width;   ///< full width (half-maximum crossings), pixels
  std::vector<double> ink;     ///< peak ink density across the stroke, [0, 1]
  double dry_brush_ratio = 0;  ///< fraction of the footprint below half the stroke's density
};

/// Refines a traced pixel path. density: CV_32F ink density (0 paper .. 1 black);
/// dist: the ink mask's L2 distance transform (CV_32F), for the search radius.
/// Both in the same frame as path.
StrokeProfile refine_stroke_profile(const Polyline& path, const cv::Mat& density,
                                    const cv::Mat& dist, const StrokeProfileOptions& options = {});

/// Bilinear sample of a CV_32F image at (x, y) (pixel centres at integers), 0 outside.
float sample_bilinear(const cv::Mat& img, double x, double y);

/// Gaussian smoothing of a polyline's coordinates along its index (kernel
/// shrinks at the ends so the end points stay put). sigma in samples.
Polyline smooth_polyline(const Polyline& line, double sigma);

}  // namespace inkflow
