// The water inside a user's flow region (TVCG 2016 Sec. 4.2: the strokes that
// depict water are told from the rest of the painting): the open paper or
// silk bounded by ink masses and shores. Water is paper that is either bare or
// carries ink drawn along the flow (ripple lines, wash bands); land is where
// ink masses lie and where the ink is "rough": ink whose local orientation is
// incoherent (foliage dots, rock texture strokes, cun) or runs across the flow
// (reeds, tree trunks, poles, figures).
#pragma once

#include <opencv2/core.hpp>

#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct WaterMaskOptions {
  /// Gaussian of the structure tensor that gives the ink's local orientation, pixels.
  double orientation_sigma = 3.0;
  /// Ink counts as drawn along the flow when its line orientation lies within
  /// this many degrees of the flow direction (of its normal, for strokes
  /// painted perpendicular to the flow).
  double aligned_deg = 30.0;
  /// Radius of the window over which rough ink is averaged, pixels.
  double clutter_radius = 10.0;
  /// Mean rough ink density in that window above which a pixel is land, [0, 1].
  /// 0.03 (0.035 until 2026-12-17): on the labelled real set the moving ink
  /// off the water fell in 16 of 20 variations of the two painted lakes (the
  /// houses below Lan Ying's lake stopped being water), for at most 2.9
  /// points of the painted water moving.
  double clutter_threshold = 0.03;
  /// Pixels round ink masses (rocks, banks) that are land too.
  double mass_margin = 4.0;
  /// Land is closed by a disc of this radius (foliage dots join into one tree), pixels.
  double close_radius = 6.0;
  /// Colour: paper whose chromaticity (r, g = R, G over R + G + B, times 100,
  /// after a Gaussian of colour_sigma pixels) lies farther than this from the
  /// paper's own is coloured land (mineral blue and green, seals). Neutral ink
  /// darkens the paper without moving its chromaticity, so ink washes pass. 0 = off.
  double colour_threshold = 4.0;
  double colour_sigma = 5.0;
  /// Water components smaller than this fraction of the region are dropped.
  double min_area_fraction = 0.01;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("orientation_sigma", orientation_sigma,
      {"px", Range::between(0.5, 20),
       "Gaussian of the structure tensor giving the ink's local orientation"});
    v("aligned_deg", aligned_deg,
      {"deg", Range::between(0, 90),
       "ink within this of the flow direction (its normal, for perpendicular strokes) is drawn "
       "along it"});
    v("clutter_radius", clutter_radius,
      {"px", Range::between(1, 100), "radius of the window over which rough ink is averaged"});
    v("clutter_threshold", clutter_threshold,
      {"", Range::between(0, 1),
       "mean rough ink density in that window above which a pixel is land"});
    v("mass_margin", mass_margin,
      {"px", Range::between(0, 100), "pixels round ink masses (rocks, banks) that are land too"});
    v("close_radius", close_radius,
      {"px", Range::between(0, 100),
       "land is closed by a disc of this radius (foliage dots join into one tree)"});
    v("colour_threshold", colour_threshold,
      {"", Range::between(0, 100),
       "paper farther than this from the paper's chromaticity (x100) is coloured land (0 = off)"});
    v("colour_sigma", colour_sigma,
      {"px", Range::between(0.5, 50), "Gaussian before the chromaticity is measured"});
    v("min_area_fraction", min_area_fraction,
      {"", Range::between(0, 1),
       "water components smaller than this fraction of the region are dropped"});
  }
};

/// Estimates the water inside a flow region.
/// painting: CV_8UC3 BGR; density: CV_32F ink density in [0, 1]
/// (compute_ink_density), W x H; rough: CV_32F rough ink (rough_ink) of the
/// same size; masses: CV_8UC1 ink-mass mask (find_ink_masses), 255 inside,
/// or empty; region: CV_8UC1 flow region, 255 inside (all inputs in one
/// pixel frame, origin top-left, y down).
/// Returns CV_8UC1 W x H, 255 = water (always inside region).
cv::Mat estimate_water_mask(const cv::Mat& painting, const cv::Mat& density, const cv::Mat& rough,
                            const cv::Mat& masses, const cv::Mat& region,
                            const WaterMaskOptions& options = {});

/// Distance of each pixel's chromaticity from the paper's (the median over
/// region pixels with density below 0.1), x 100. CV_32F, painting's size.
cv::Mat chromaticity_distance(const cv::Mat& painting, const cv::Mat& density,
                              const cv::Mat& region, double sigma);

/// Per-pixel roughness of the ink (the quantity estimate_water_mask averages):
/// density where the ink is not a coherent line along the flow, 0 elsewhere.
/// density: CV_32F in [0, 1]; ink: CV_8UC1 ink mask (segment_ink), 255 = ink;
/// direction: the global flow direction (x right, y down); perpendicular:
/// the painter's strokes run across it. CV_32F W x H in [0, 1].
cv::Mat rough_ink(const cv::Mat& density, const cv::Mat& ink, const Vec2& direction,
                  bool perpendicular, const WaterMaskOptions& options = {});

}  // namespace inkflow
