// Placement and removal along the field (TVCG 2016 Sec. 5.4): a stroke's
// control points are advected back (upstream) and forward (downstream) from
// where it was painted with the snake rule of Eq. 2, recording where and when
// it can be placed and where it must be removed (an obstacle, the edge of the
// flow region, a circulating region).
#pragma once

#include <functional>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct StrokeTrackOptions {
  double max_frames = 400;  ///< how far back and forward to trace, frames
  double min_speed = 0.02;  ///< slower than this (px/frame) the stroke stops
  /// The moving end is checked this often along each step, pixels: it stops
  /// before an obstacle or the region's edge, part-way through a step.
  double sub_step = 4.0;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("max_frames", max_frames, {"frames", Range::above(0), "how far back and forward to trace"});
    v("min_speed", min_speed,
      {"px/frame", Range::at_least(0), "slower than this the stroke stops"});
    v("sub_step", sub_step,
      {"px", Range::between(0.25, 1000),
       "the moving end is checked this often along a step; it stops part-way at an obstacle"});
  }
};

/// The control points of one stroke at snake steps along the field, with the
/// time (frames, 0 = as painted) of each step.
struct StrokeTrack {
  std::vector<Polyline> steps;                    ///< steps[k]: control points, head last
  std::vector<double> times;                      ///< increasing; times[painted] == 0
  int painted = 0;                                ///< index of the painted position
  double t_min() const { return times.front(); }  ///< placement time (<= 0)
  double t_max() const { return times.back(); }   ///< removal time (>= 0)
  /// Control points at time t (clamped to the track), interpolated between steps.
  Polyline at(double t) const;
};

/// Traces the track. control: control points oriented downstream (head last);
/// blocked: nx * ny cell mask of the field's grid where a stroke must not go
/// (obstacles, circulating regions; may be empty); inside: where the stroke
/// may go, painting pixels (its destined region; empty = anywhere in the
/// field); each snake step moves the head (forward) or the tail (backward) by
/// the mean control spacing, the last one only as far as the way is free
/// (checked every options.sub_step px).
StrokeTrack build_stroke_track(const Polyline& control, const FlowGrid& field,
                               const std::vector<unsigned char>& blocked,
                               const StrokeTrackOptions& options = {},
                               const std::function<bool(const Vec2&)>& inside = {});

}  // namespace inkflow
