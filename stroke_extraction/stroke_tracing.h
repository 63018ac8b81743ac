// Tracing strokes through the skeleton graph: at each junction every arm
// continues along its smoothest continuation; broken dry-brush strokes are
// re-joined across short aligned gaps (TVCG 2016 Sec. 4.2).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"
#include "stroke_extraction/skeleton_graph.h"

namespace inkflow {

struct StrokeTracingOptions {
  double max_turn_deg = 50.0;  ///< largest deflection for continuing through a junction, degrees
  /// Gaps between the ink tips (skeleton ends moved out by half the width) up
  /// to gap_factor * width + gap_min pixels are bridged.
  double gap_factor = 0.6;
  double gap_min = 2.5;             ///< pixels
  double gap_max_angle_deg = 35.0;  ///< each end must point at the other within this angle, degrees
  double direction_length = 8.0;    ///< arc length used to estimate an arm's direction, pixels
  double max_ink_ratio =
      0.3;  ///< gaps are bridged only between ends whose ink differs less (relative)
  double ink_weight = 1.0;  ///< weight of the ink difference in junction pairing

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("max_turn_deg", max_turn_deg,
      {"deg", Range::between(0, 180), "largest deflection for continuing through a junction"});
    v("gap_factor", gap_factor,
      {"", Range::at_least(0),
       "gaps between ink tips up to gap_factor * width + gap_min are bridged"});
    v("gap_min", gap_min, {"px", Range::at_least(0), "see gap_factor"});
    v("gap_max_angle_deg", gap_max_angle_deg,
      {"deg", Range::between(0, 180), "each end must point at the other within this angle"});
    v("direction_length", direction_length,
      {"px", Range::above(0), "arc length used to estimate an arm's direction"});
    v("max_ink_ratio", max_ink_ratio,
      {"", Range::at_least(0),
       "gaps are bridged only between ends whose ink differs less (relative)"});
    v("ink_weight", ink_weight,
      {"", Range::at_least(0), "weight of the ink difference in junction pairing"});
  }
};

/// One traced stroke: its pixel-centre polyline (painting pixels), ordered
/// from one end to the other, and whether it is an arc of a mesh
/// (SkeletonJunction::in_mesh: traced no further than the net's contacts).
struct TracedStroke {
  Polyline line;
  bool net_arc = false;
};

/// The strokes of graph, one per chain of branches paired through junctions
/// (smallest deflection first) or bridged across gaps.
/// density: the CV_32F ink density (same frame), so arms of different ink are
/// not joined; dist: the ink mask's distance transform.
std::vector<TracedStroke> trace_strokes(const SkeletonGraph& graph, const cv::Mat& density,
                                        const cv::Mat& dist,
                                        const StrokeTracingOptions& options = {});

}  // namespace inkflow
