// Tracing strokes through the skeleton graph: at each junction every arm
// continues along its smoothest continuation; broken dry-brush strokes are
// re-joined across short aligned gaps (TVCG 2016 Sec. 4.2).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "stroke_extraction/skeleton_graph.h"

namespace inkflow {

struct StrokeTracingOptions {
  double max_turn_deg = 50.0;     ///< largest deflection for continuing through a junction, degrees
  double gap_factor = 2.5;        ///< gaps up to gap_factor * width + gap_min pixels are bridged
  double gap_min = 5.0;           ///< pixels
  double gap_max_angle_deg = 35.0;  ///< each end must point at the other within this angle, degrees
  double direction_length = 8.0;  ///< arc length used to estimate an arm's direction, pixels
};

/// Pixel-centre polylines (painting pixels), one per stroke, each ordered from
/// one end to the other.
std::vector<Polyline> trace_strokes(const SkeletonGraph& graph, const cv::Mat& dist,
                                    const StrokeTracingOptions& options = {});

}  // namespace inkflow
