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
  /// A block is paper when its tone is at least this fraction of the
  /// lighting model's there (or of its neighbourhood's paper,
  /// local_paper_radius); darker blocks hold ink and are filled from the
  /// paper round them.
  double paper_tolerance = 0.9;
  /// A block darker than the lighting model is still paper when it is at
  /// least paper_tolerance of the 90th-percentile block within this many
  /// blocks of it (the paper round it is as dark: aged or shaded silk at a
  /// corner that the model, one quadratic over the whole area, does not
  /// follow). 0 = the model alone (until 2026-12-17). 6 (192 px at block
  /// 32): Wang Ximeng's lake with the rectangle 60 px larger read its shaded
  /// corner's ripple net as ink there (density 0.094 -> 0.168), so the
  /// corner became land and 54 % of its painted water moved (68 % now).
  int local_paper_radius = 6;
  double denoise_sigma =
      0.0;  ///< Gaussian pre-filter of the density map, pixels (segmentation smooths on its own)
  /// Darkest-ink density (scan_darkest_ink) the thresholds on density are set
  /// for: a scan whose darkest ink reads paler (flat levels, lifted blacks,
  /// faded ink) has its density raised to it, by at most 2 times
  /// (contrast_gain). 0 = the density as measured. 0.56 lies just under the
  /// palest material the thresholds were tuned on (faded synthetic paintings
  /// 0.58-0.60, Xie Shichen's scan 0.66, the labelled crops 0.70-0.94).
  double contrast_reference = 0.56;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("block", block, {"px", Range::between(4, 4096), "background block size"});
    v("paper_percentile", paper_percentile,
      {"", Range::between(0, 1), "brightness percentile taken as a block's paper tone"});
    v("paper_tolerance", paper_tolerance,
      {"", Range::between(0, 1),
       "a block is paper when at least this fraction of the lighting model (or of its "
       "neighbourhood's paper)"});
    v("local_paper_radius", local_paper_radius,
      {"blocks", Range::between(0, 64),
       "a block darker than the lighting model is paper when near the 90th-percentile block "
       "within this many blocks (0 = the model alone)"});
    v("denoise_sigma", denoise_sigma,
      {"px", Range::between(0, 20), "Gaussian pre-filter of the density map (0 = none)"});
    v("contrast_reference", contrast_reference,
      {"", Range::between(0, 1),
       "darkest-ink density the thresholds suit: a paler scan's density is raised to it, "
       "at most 2 times (0 = as measured)"});
  }
};

struct InkDensity {
  cv::Mat density;     ///< CV_32F, 0 = paper, 1 = black, same size as the input
  cv::Mat background;  ///< CV_32F estimated paper brightness (0..255 grey)
  double noise = 0.0;  ///< robust standard deviation of density over the paper
};

/// Computes the ink density map of a CV_8UC3 (BGR) or CV_8UC1 scan.
/// Each block's paper tone is its paper_percentile brightness. Paper blocks
/// are those near a smooth lighting model (a quadratic over the blocks,
/// refitted without the darker ones) or near the paper of their own
/// neighbourhood (local_paper_radius), so rocks and banks do not pass for
/// paper while shaded corners do; ink-covered blocks are filled from the
/// paper around them; the result is smoothed and enlarged bicubically.
/// density = (background - grey) / background.
InkDensity compute_ink_density(const cv::Mat& image, const InkDensityOptions& options = {});

/// The scan's darkest ink: the 99.99th percentile of compute_ink_density over
/// the whole painting (CV_8UC3 BGR or CV_8UC1, any size), taken at most
/// max_pixels large (area-averaged, the paper blocks as large on the
/// painting). In [0, 1]. It reads the scan's levels (a flat or pale
/// reproduction reads low), not a region's: pale ripples on a painting with
/// dark trees keep their density, and so does a pale painting with a few dark
/// accents (the percentile is high: 1 pixel in 10 000).
double scan_darkest_ink(const cv::Mat& painting, const InkDensityOptions& options = {},
                        double max_pixels = 1.5e6);

/// The factor a scan's density is multiplied by: contrast_reference /
/// darkest within [1, 2]; 1 where contrast_reference is 0 (or darkest is
/// not above 0).
double contrast_gain(double darkest, const InkDensityOptions& options);

/// density := min(1, gain density), noise := gain noise (the thresholds that
/// follow the paper noise keep their place). gain >= 1.
void apply_contrast_gain(InkDensity& ink, double gain);

/// Converts a BGR scan to the grey used for ink (weighted toward red, where
/// yellowed paper and stains differ least from clean paper). CV_32F 0..255.
cv::Mat ink_grey(const cv::Mat& image);

}  // namespace inkflow
