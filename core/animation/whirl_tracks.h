// Closed whirl tracks (TVCG 2016 Sec. 5.6): particles started along a radius
// of a whirl are traced with a small step through the whirling field; the
// tracks that close on themselves are kept when they are evenly spread and
// do not collide, and whirl strokes then circulate along them.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct WhirlTrackOptions {
  int seeds = 10;            ///< particles started along a radius of the whirl
  double step = 0.5;         ///< tracing step, painting pixels
  double min_spacing = 5.0;  ///< kept tracks are at least this far apart, px
  double closure = 0.15;     ///< a loop closes within this fraction of its radius of its start
  int max_steps = 40000;     ///< per particle
  double max_offset = 6.0;   ///< whirl strokes further (mean, px) from their track stay still
  double max_turn = 0.05;    ///< strokes turn round the centre at most this fast, rad/frame

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("seeds", seeds,
      {"", Range::between(1, 100), "particles started along a radius of the whirl"});
    v("step", step, {"px", Range::above(0.05), "tracing step"});
    v("min_spacing", min_spacing,
      {"px", Range::at_least(0), "kept tracks are at least this far apart"});
    v("closure", closure,
      {"", Range::above(0), "a loop closes within this fraction of its radius of its start"});
    v("max_steps", max_steps, {"", Range::between(1, 10000000), "tracing steps per particle"});
    v("max_offset", max_offset,
      {"px", Range::at_least(0), "whirl strokes farther (mean) from their track stay still"});
    v("max_turn", max_turn,
      {"rad/frame", Range::above(0), "strokes turn round the centre at most this fast"});
  }
};

/// A closed track: a loop of points with arc length and travel time.
struct ClosedTrack {
  Polyline points;           ///< the loop, first point not repeated; painting pixels
  std::vector<double> arc;   ///< arc length at each point (arc[0] = 0), px
  std::vector<double> time;  ///< travel time at each point (time[0] = 0), frames
  double length = 0;         ///< total arc length, px
  double period = 0;         ///< time for one round, frames
  double radius = 0;         ///< mean distance from the whirl centre, px

  /// The point at arc length s (wrapped round the loop).
  Vec2 at_arc(double s) const;
  /// Arc length reached at travel time t (wrapped), and the travel time at arc s.
  double arc_at_time(double t) const;
  double time_at_arc(double s) const;
  /// Arc length of the loop point nearest p.
  double project(const Vec2& p) const;
  /// n points from arc s_end - len to s_end (a section ending at its head).
  Polyline section(double s_end, double len, int n) const;
};

/// Traces and selects the closed tracks of one whirl, innermost first.
/// field: the flow field (px/frame); region: the whirl's circulating region;
/// through: points tracks should pass (the whirl strokes' middles, painting
/// pixels): their tracks are traced first and kept first, then particles
/// evenly spread along a radius fill in where they do not collide.
std::vector<ClosedTrack> whirl_tracks(const FlowGrid& field, const CirculatingRegion& region,
                                      const WhirlTrackOptions& options = {},
                                      const std::vector<Vec2>& through = {});

}  // namespace inkflow
