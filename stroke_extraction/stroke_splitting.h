// Splitting a traced stroke where another begins: two ripple lines laid tip to
// tip (one's tail over the next one's head) leave one unbroken skeleton, so
// the tracer follows them as one. Along such a trace the ink or the width
// steps from one steady level to another where the second brush stroke takes
// over; a single brush stroke changes gradually, or at its tapered tips
// (TVCG 2016 Sec. 4.2: each stroke is one brush movement; issue 11 item 8,
// strokes merged in dense paintings).
#pragma once

#include <vector>

#include "core/options_schema.h"
#include "stroke_extraction/stroke_profile.h"

namespace inkflow {

struct StrokeSplitOptions {
  /// A trace is cut where the median peak ink over the window after a point
  /// is this many times that over the window before it (or the other way
  /// round), both windows steady. 1 = never split on ink.
  double ink_ratio = 1.5;
  /// The same for the median width (both windows' widths steady too).
  /// 1 = never split on width.
  double width_ratio = 1.8;
  /// Length of each of the two windows compared, pixels.
  double window = 12.0;
  /// Gap between the windows (where the two strokes overlap), pixels.
  double gap = 4.0;
  /// A window is steady when the mean absolute deviation of its values from
  /// their median is at most this fraction of the median.
  double steadiness = 0.08;
  /// No cut within this far of a trace's ends (a brush's tapered tip is a
  /// step of its own), pixels.
  double end_margin = 12.0;
  /// Both pieces of a cut are at least this long, pixels.
  double min_piece = 28.0;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("ink_ratio", ink_ratio,
      {"", Range::at_least(1),
       "a trace is cut where the steady ink after a point is this many times that before it, "
       "or the other way round (1 = never)"});
    v("width_ratio", width_ratio,
      {"", Range::at_least(1), "the same for the steady width (1 = never)"});
    v("window", window, {"px", Range::above(0), "length of each of the two windows compared"});
    v("gap", gap, {"px", Range::at_least(0), "gap between the two windows"});
    v("steadiness", steadiness,
      {"", Range::between(0, 1),
       "a window is steady when its values' mean absolute deviation from their median is at "
       "most this fraction of it"});
    v("end_margin", end_margin,
      {"px", Range::at_least(0), "no cut within this far of a trace's ends (tapered tips)"});
    v("min_piece", min_piece, {"px", Range::at_least(0), "both pieces of a cut are this long"});
  }
};

/// Cuts a refined stroke profile where its ink or width steps between two
/// steady levels (StrokeSplitOptions). profile: samples `spacing` px apart
/// along the stroke (refine_stroke_profile's output, painting pixels, origin
/// top-left, y down), centre, width and ink of one length. Returns the
/// pieces in order along the stroke, each with its own samples (the cut
/// sample ends one piece and starts the next); the profile itself, whole,
/// when no step qualifies. Every piece keeps the profile's dry_brush_ratio.
std::vector<StrokeProfile> split_at_steps(const StrokeProfile& profile, double spacing,
                                          const StrokeSplitOptions& options = {});

}  // namespace inkflow
