// Circulating field synthesis (TVCG 2016 Sec. 5.2): in each circulating region
// the Laplace equation is solved for omega with omega = 1 on the central
// singularity and 0 on the region's boundary; the whirling field is the
// gradient turned by 90 degrees, the radiant field the gradient itself; they
// are blended into the field with a smooth falloff towards the boundary,
// where a point vortex continuing the whirl's speed like 1/r takes over.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

/// Solves the discrete Laplace equation (5-point stencil with cell spacing dx,
/// dy) on an nx x ny grid: cells with fixed[c] != 0 keep value[c] (Dirichlet),
/// the others get the harmonic interpolation; cells outside the grid count as
/// fixed at 0. Returns nx * ny values (row-major). Sparse Cholesky (Eigen).
std::vector<double> solve_harmonic(int nx, int ny, double dx, double dy,
                                   const std::vector<unsigned char>& fixed,
                                   const std::vector<double>& value);

struct WhirlOptions {
  double centre_radius = 1.0;  ///< cells within this many cells of the centre hold omega = 1
  /// Whirl speed of a region found in the painting, in units of the stream
  /// speed round the region (0.9: the painted eddies' turn against the
  /// stream; 1.5 before the stream through the region was projected).
  double speed = 0.9;
  /// The same for a whirl the user placed (CirculatingRegion::placed): it
  /// rules its disc, so its eye stays where it was put.
  double placed_speed = 1.5;
  double blend = 0.3;       ///< whirl weight = smoothstep(0, blend, omega)
  int stream_sweeps = 200;  ///< relaxation sweeps of the stream interpolated through a region
  /// The stream interpolated through a region is made divergence-free with no
  /// flow into the obstacles (a pressure projection, as in stable_fluids.h):
  /// it parts round a rock inside the region and slows in its lee, as water
  /// does, instead of running through the rock's wake at the ring's speed.
  bool project_stream = true;
  double min_profile = 0.3;  ///< clamp of |grad omega| / its region mean
  double max_profile = 3.0;
  /// Beyond the whirl's own ring (omega = blend) its speed decays like 1/r
  /// where the blend weight falls (an eddy turns the water round it, issue
  /// 11), faded out by this many region radii; 1 = inside the region only
  /// (the default: farther out it costs the open water more than it gains);
  /// < 1 = off.
  double far_reach = 1.0;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("centre_radius", centre_radius,
      {"cells", Range::at_least(0), "cells this near the centre hold omega = 1 (Sec. 5.2)"});
    v("speed", speed,
      {"", Range::at_least(0),
       "speed of a whirl found in the painting, in units of the stream speed round it"});
    v("placed_speed", placed_speed,
      {"", Range::at_least(0), "the same for a whirl the user placed (its eye stays put)"});
    v("stream_sweeps", stream_sweeps,
      {"", Range::at_least(0), "relaxation sweeps of the stream interpolated through a region"});
    v("project_stream", project_stream,
      {"",
       {},
       "the stream through a region is made divergence-free round its obstacles (it slows in a "
       "rock's lee)"});
    v("blend", blend, {"", Range::above_to(0, 1), "whirl weight = smoothstep(0, blend, omega)"});
    v("min_profile", min_profile,
      {"", Range::at_least(0), "clamp of |grad omega| / its region mean, low"});
    v("max_profile", max_profile, {"", Range::above(0), "clamp, high"});
    v("far_reach", far_reach,
      {"region radii", Range::at_least(0),
       "beyond the ring the whirl decays like 1/r, faded out by this (< 1 = off)"});
    v.rule(max_profile >= min_profile, "max_profile", "must be >= min_profile");
  }
};

/// Harmonic omega of one region on the field's grid (0 outside the region).
std::vector<double> region_omega(const FlowGrid& grid, const CirculatingRegion& region,
                                 const std::vector<unsigned char>& solid,
                                 double centre_radius = 1.0);

/// Blends the whirling (or, for radiant regions, the radiant) field of every
/// region into field, in place: inside a region the stream is re-interpolated
/// from the field round it (propagate_fill + relax_fill) and, with
/// project_stream, made divergence-free round the obstacles; the whirl W (speed
/// = options.speed * the stream speed round the region, times |grad omega| /
/// its mean, clamped) is added with weight smoothstep(0, blend, omega), and
/// the stream fades out where omega > blend. Solid cells stay 0.
void synthesize_circulating_field(FlowGrid& field, const std::vector<CirculatingRegion>& regions,
                                  const std::vector<unsigned char>& solid,
                                  const WhirlOptions& options = {});

}  // namespace inkflow
