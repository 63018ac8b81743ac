// Group timing and stroke animation (TVCG 2016 Sec. 5.4, 5.5): every streaming
// stroke lives in cycles along its track (placed upstream, passing its painted
// place at the peak of its ink, removed downstream), fading by the alpha map;
// two instances per stroke half a cycle apart keep the ink density of the
// painting; the strokes of a stroke pattern group share their main stroke's
// period so the pattern moves as one.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/animation/ink_fading.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_track.h"
#include "core/field/flow_grid.h"
#include "core/stroke.h"

namespace inkflow {

struct TimelineOptions {
  InkFadingOptions fading;
  StrokeTrackOptions track;
  double hold_frames = 16;  ///< frame 0 shows every stroke at full ink; that hold fades over this
  double edge_frames = 16;  ///< alpha fades in/out over this near the ends of a track
  int loop_frames = 0;      ///< > 0: periods divide this, so frame loop_frames == frame 0 (no hold)
  nlohmann::json to_json() const;
};

/// One drawn instance of a stroke at a frame.
struct StrokeInstance {
  int stroke = -1;            ///< index into the strokes
  Polyline skeleton;          ///< deformed skeleton, painting pixels
  std::vector<double> alpha;  ///< ink alpha per skeleton point, [0, 1]
};

class StrokeTimeline {
 public:
  /// strokes, groups (stroke indices), field (px/frame) and blocked (cells
  /// strokes must not enter: obstacles, circulating regions; may be empty).
  StrokeTimeline(const std::vector<SkeletalStroke>& strokes, const PatternGroups& groups,
                 const FlowGrid& field, const std::vector<unsigned char>& blocked,
                 const TimelineOptions& options = {});

  /// The visible instances at a frame (alpha > 0 somewhere).
  std::vector<StrokeInstance> at(double frame) const;
  /// Cycle period of a stroke, frames.
  double period(int stroke) const { return state_[stroke].period; }
  const StrokeTrack& track(int stroke) const { return state_[stroke].track; }

 private:
  struct State {
    bool animated = false;
    double period = 0;  ///< cycle length, frames
    double t_mid = 0;   ///< phase at which the stroke's middle is at full ink (passes its place)
    double fade_scale = 1;  ///< period / natural fade cycle
    StrokeTrack track;
    BSpline path;                     ///< the flow path, oriented downstream
    std::vector<Vec2> skeletal;       ///< skeleton in skeletal coordinates of the flow path
    std::vector<double> splits, arc;  ///< fading splits and skeleton arc lengths
  };
  const std::vector<SkeletalStroke>& strokes_;
  TimelineOptions o_;
  std::vector<State> state_;
  StrokeInstance make(int k, double phase, double hold, bool suppressed) const;
};

}  // namespace inkflow
