// The RBF field of a painterly region (interactive vector fields for
// painterly rendering): pseudo-gradients of the region's mask (1 inside, 0
// outside, Sobel) on its border, averaged on an M x M grid of blocks, M chosen
// per region so the control-point count falls in a configured range; their
// perpendiculars, which run along the border, are interpolated over the
// region by two thin-plate RBFs (core/field/thin_plate_rbf.h).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/field/thin_plate_rbf.h"
#include "core/options_schema.h"

namespace inkflow {

struct RegionRbfOptions {
  int min_controls = 12;  ///< control points at least (when the border allows)
  int max_controls = 60;  ///< control points at most

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("min_controls", min_controls,
      {"", Range::between(3, 10000), "RBF control points at least (when the border allows)"});
    v("max_controls", max_controls, {"", Range::between(3, 10000), "RBF control points at most"});
  }
};

struct RegionControls {
  std::vector<ControlVector> controls;  ///< unit vectors along the border, painting pixels
  int block = 0;                        ///< M, pixels
};

/// The control vectors of a region. mask: CV_8UC1, non-zero = the region
/// (painting pixels). Each block of M x M pixels holding border pixels gives
/// one control at their mean position, valued by the perpendicular
/// (-g_y, g_x) of their mean pseudo-gradient g, normalised (blocks whose
/// gradients cancel are skipped). M is the smallest block size whose count
/// is at most max_controls (bisection): the most detail the cap allows. A
/// border too short for min_controls keeps the count of M = 2 px.
RegionControls region_border_controls(const cv::Mat& mask, const RegionRbfOptions& options = {});

/// The region's RBF field on the grid (nx x ny cells over region), unit
/// control vectors interpolated (magnitudes are not normalised). Throws
/// ProcessingError when the region has fewer than 3 usable controls.
FlowGrid region_rbf_field(const cv::Mat& mask, int nx, int ny, const Rect& region,
                          const RegionRbfOptions& options = {});

}  // namespace inkflow
