// The hybrid field of a painterly region (interactive vector fields for
// painterly rendering, "hybrid field"): the RBF field t near the region's
// border, the fluid v inside, blended by the distance d to the border:
//   ((w - d) / w) t + (d / w) v   for d < w,
//   t                             for d >= w where |v| < r (the fluid is still),
//   v                             otherwise.
// The paper prints the first weight as (d - w) / w, which is not a convex
// blend (it is negative for d < w); this is the convex form it means.
#pragma once

#include <opencv2/core.hpp>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

struct HybridOptions {
  double width = 24.0;     ///< w: the band along the border where t blends into v, px
  double min_speed = 0.1;  ///< r: inside, where |v| < r the RBF field stands, px/frame

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("width", width, {"px", Range::above(0), "w: the border band where the RBF field blends in"});
    v("min_speed", min_speed,
      {"px/frame", Range::at_least(0), "r: inside, where |fluid| < r the RBF field stands"});
  }
};

/// The blend per cell. rbf, fluid: the same grid; border_distance: CV_32F
/// painting-sized distance (pixels) to the region's border
/// (cv::distanceTransform of the region mask), sampled at cell centres.
/// The RBF field is scaled to the fluid's mean speed first (unit control
/// vectors against px/frame), so the blend does not jump in magnitude.
FlowGrid hybrid_field(const FlowGrid& rbf, const FlowGrid& fluid, const cv::Mat& border_distance,
                      const HybridOptions& options = {});

}  // namespace inkflow
