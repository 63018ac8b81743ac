// Ink fading (TVCG 2016 Sec. 5.5): a stroke's ink alpha follows the alpha map
// eta = 10, 12, ..., 180, 178, ..., 0 (out of 180) over its life, so it
// appears and disappears without popping. Long strokes fade segment by
// segment, split at the peaks and valleys of their oscillation, and the fade
// period grows with the stroke's length.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

/// The alpha map, as fractions of 180: 10/180, 12/180, ..., 1, 178/180, ..., 0.
/// 176 entries.
const std::vector<double>& ink_alpha_map();

struct InkFadingOptions {
  double base_period = 48.0;       ///< frames the map takes for a short stroke
  double period_per_pixel = 0.25;  ///< extra frames per pixel of stroke length
  double max_period = 176.0 * 4;   ///< longest period, frames
  double segment_delay =
      0.35;  ///< each segment starts this fraction of the period after the previous...
  double max_total_delay =
      0.2;  ///< ...but the last starts at most this fraction of the period after the first
  double min_segment = 24.0;  ///< segments shorter than this (px) merge with their neighbour

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("base_period", base_period,
      {"frames", Range::at_least(40),
       "the alpha map's period for a short stroke (faster fading pops; Sec. 5.5)"});
    v("period_per_pixel", period_per_pixel,
      {"frames/px", Range::at_least(0), "extra frames per pixel of stroke length"});
    v("max_period", max_period, {"frames", Range::above(0), "longest period"});
    v("segment_delay", segment_delay,
      {"", Range::between(0, 1),
       "each segment starts this fraction of the period after the previous ..."});
    v("max_total_delay", max_total_delay,
      {"", Range::between(0, 1), "... the last at most this fraction after the first"});
    v("min_segment", min_segment,
      {"px", Range::at_least(0), "segments shorter than this merge with their neighbour"});
    v.rule(max_period >= base_period, "max_period", "must be >= base_period");
  }
};

/// The delay between consecutive segments' fades, as a fraction of the period:
/// min(segment_delay, max_total_delay / segments).
double segment_step(std::size_t segments, const InkFadingOptions& options = {});

/// The frames the alpha map takes for a stroke of this length.
double fade_period(double length, const InkFadingOptions& options = {});

/// Alpha at phase t in frames since the map started (0 before, 0 after its end),
/// linear between map entries; the map is stretched to period frames.
double fade_alpha(double t, double period);

/// Arc-length positions (pixels from the skeleton's first point) where the
/// stroke splits into fading segments: the peaks and valleys of the skeleton's
/// signed offset from its flow path. First 0 and last = length included;
/// segments shorter than min_segment merge.
std::vector<double> fading_splits(const SkeletalStroke& stroke,
                                  const InkFadingOptions& options = {});

/// Alpha per skeleton point of a stroke at frame t of its life cycle (t = 0:
/// the first segment starts to appear). Segment k runs the map delayed by
/// k * segment_step * period; the whole cycle lasts fade_cycle() frames.
std::vector<double> stroke_alpha(const SkeletalStroke& stroke, double t,
                                 const InkFadingOptions& options = {});

/// The same with the stroke's fading_splits and skeleton arc lengths given
/// (precomputed, for per-frame use).
std::vector<double> stroke_alpha(const SkeletalStroke& stroke, double t,
                                 const std::vector<double>& splits, const std::vector<double>& arc,
                                 const InkFadingOptions& options = {});

/// Frames from the first segment appearing to the last one gone.
double fade_cycle(const SkeletalStroke& stroke, const InkFadingOptions& options = {});

}  // namespace inkflow
