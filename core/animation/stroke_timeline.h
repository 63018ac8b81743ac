// Group timing and stroke animation (TVCG 2016 Sec. 5.4-5.6).
//
// Every animated stroke lives in activations: an activation places the stroke
// upstream, carries it along its track (snake advection, Eq. 2) and removes it
// downstream, its ink following the alpha map of ink fading. Activations of a
// stroke start every life / N frames, N >= 2 in flight at once, and a gain on
// the alpha makes the stroke's ink, averaged over time, equal its painted ink,
// so the density of the painting holds (5.5). The activation rules: the main
// stroke and the transition strokes of a group share the group's clock (the
// pattern moves as one); decoration strokes start off that clock by a seeded
// jitter and fill in between. Streaming strokes stay inside their group's
// destined region (and the paired region downstream, 5.4). Whirl strokes
// circulate along closed tracks and now and then move to a neighbouring track
// when they are placed again; ripple strokes start at the centre and travel
// outward, blending from one ripple stroke into the next at its radius and
// fading at the radiant boundary (5.6).
//
// Frame 0 shows the painting: a "painted" instance of every stroke at full
// ink in its place, moving on with the flow while it fades over hold_frames,
// as the scheduled activations fade in. With looping the painted instances
// arrive at their places again at the loop's end, so the last frame leads
// into frame 0.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/animation/destined_region.h"
#include "core/animation/ink_fading.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_track.h"
#include "core/animation/whirl_tracks.h"
#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

struct TimelineOptions {
  InkFadingOptions fading;
  StrokeTrackOptions track;
  DestinedRegionOptions destined;
  WhirlTrackOptions whirl;
  /// Frame 0's painted instances fade over this, frames; with the alpha map's
  /// fastest change (boosted by the gain) it keeps every change <= 1/10 per frame.
  double hold_frames = 36;
  double edge_frames = 36;  ///< alpha fades in/out over this near the ends of a track, frames
  int loop_frames = 0;      ///< > 0: everything repeats after this many frames
  int max_instances = 4;    ///< activations of one stroke in flight at most
  double max_gain = 1.5;    ///< alpha gain at most: alpha a becomes min(1, a (1 + (gain - 1) a))
  double min_track_fraction =
      0.25;  ///< strokes whose track is shorter than this fraction of their life stay still
  double decoration_jitter =
      0.5;  ///< decorations start up to this fraction of an activation spacing off the group clock
  double swap_probability = 0.2;   ///< a whirl stroke moves to a neighbouring track when placed
  double ripple_fade_frames = 16;  ///< ripples fade in and out over at least this, frames
  std::uint64_t seed = 1;          ///< group clocks, decoration jitter and track swaps

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("fading", fading, {"", {}, "ink fading by the alpha map (Sec. 5.5)"});
    v("track", track, {"", {}, "stroke tracks along the field"});
    v("destined", destined, {"", {}, "destined regions and valves (Sec. 5.4)"});
    v("whirl", whirl, {"", {}, "whirl tracks"});
    v("hold_frames", hold_frames,
      {"frames", Range::at_least(0), "frame 0's painted instances fade over this"});
    v("edge_frames", edge_frames,
      {"frames", Range::at_least(0), "alpha fades in and out over this near a track's ends"});
    v("loop_frames", loop_frames,
      {"frames", Range::at_least(0),
       "> 0: everything repeats after this many frames (0 = no loop)"});
    v("max_instances", max_instances,
      {"", Range::between(2, 16), "activations of one stroke in flight at most"});
    v("max_gain", max_gain,
      {"", Range::between(1, 4), "alpha gain: alpha a becomes min(1, a (1 + (gain - 1) a))"});
    v("min_track_fraction", min_track_fraction,
      {"", Range::between(0, 1),
       "strokes whose track is shorter than this fraction of their life stay still"});
    v("decoration_jitter", decoration_jitter,
      {"", Range::between(0, 1),
       "decorations start up to this fraction of an activation spacing off the group clock"});
    v("swap_probability", swap_probability,
      {"", Range::between(0, 1), "a whirl stroke moves to a neighbouring track when placed"});
    v("ripple_fade_frames", ripple_fade_frames,
      {"frames", Range::at_least(0), "ripples fade in and out over at least this"});
    v("seed", seed, {"", {}, "group clocks, decoration jitter and track swaps"});
  }
};

/// How a stroke moves.
enum class StrokeMotion { kStill, kStream, kWhirl, kRipple };

/// One drawn instance of a stroke at a frame.
struct StrokeInstance {
  int stroke = -1;            ///< index into the strokes
  Polyline skeleton;          ///< deformed skeleton, painting pixels
  std::vector<double> alpha;  ///< ink alpha per skeleton point, [0, 1]
};

class StrokeTimeline {
 public:
  /// strokes and their groups (stroke indices); field (px/frame); blocked:
  /// cells streaming strokes must not enter (obstacles, circulating regions,
  /// outside the flow region; may be empty); regions: the circulating regions
  /// the groups' circulating groups refer to. Keeps references to strokes.
  StrokeTimeline(const std::vector<SkeletalStroke>& strokes, const PatternGroups& groups,
                 const FlowGrid& field, const std::vector<unsigned char>& blocked,
                 const std::vector<CirculatingRegion>& regions,
                 const TimelineOptions& options = {});

  /// The visible instances at a frame (alpha > 0 somewhere), frames from 0.
  std::vector<StrokeInstance> at(double frame) const;

  StrokeMotion motion(int stroke) const { return state_[stroke].motion; }
  /// True when the stroke moves (its painted place must be inpainted away).
  bool animated(int stroke) const { return state_[stroke].motion != StrokeMotion::kStill; }
  /// Frames one activation lasts.
  double life(int stroke) const { return state_[stroke].life; }
  /// Activations in flight at once, and the alpha gain.
  int instances(int stroke) const { return state_[stroke].instances; }
  double gain(int stroke) const { return state_[stroke].gain; }
  /// Streaming strokes: the track (placement, painted place, removal).
  const StrokeTrack& track(int stroke) const { return state_[stroke].track; }
  /// Destined region per group.
  const std::vector<DestinedRegion>& destined_regions() const { return destined_; }
  /// Closed tracks per circulating group (empty for ripples).
  const std::vector<std::vector<ClosedTrack>>& closed_tracks() const { return closed_; }

 private:
  struct State {
    StrokeMotion motion = StrokeMotion::kStill;
    double life = 0;                  ///< frames of one activation
    int instances = 2;                ///< activations in flight
    double phase = 0;                 ///< activation n starts at phase + n * life / instances
    double gain = 1;                  ///< alpha gain
    double fade_scale = 1;            ///< life / natural fade cycle
    double centre = 0;                ///< life time at which the stroke is at its painted place
    std::vector<double> splits, arc;  ///< fading splits and skeleton arc lengths
    // Streaming.
    StrokeTrack track;
    BSpline path;                ///< the flow path, oriented downstream
    std::vector<Vec2> skeletal;  ///< skeleton in skeletal coordinates of the path / section
    // Whirl.
    int cgroup = -1;              ///< circulating group
    int home = -1;                ///< its closed track
    double section = 0;           ///< arc length of the section it occupies, px
    int section_points = 8;       ///< points the section is sampled with
    std::vector<double> head_on;  ///< head's arc length on each track of the whirl
    // Ripple.
    int rank = -1;      ///< innermost = 0
    double radius = 0;  ///< mean distance from the centre, px
  };
  struct Ripples {
    Vec2 centre;
    std::vector<int> strokes;   ///< innermost first
    std::vector<double> radii;  ///< of the strokes, px
    std::vector<double> time;   ///< time[r]: frames to travel from the centre to radius r px
    double spacing = 0;         ///< frames between waves
    double phase = 0;           ///< wave n starts at phase + n * spacing
    double fade_in = 0, fade_out_start = 0, life = 0;  ///< frames
    double radius_at(double age) const;
  };
  const std::vector<SkeletalStroke>& strokes_;
  TimelineOptions o_;
  std::vector<State> state_;
  std::vector<DestinedRegion> destined_;
  std::vector<std::vector<ClosedTrack>> closed_;
  std::vector<Ripples> ripples_;

  double hold(double frame) const;
  double signed_offset(double frame) const;
  double eased(double d) const;
  std::vector<double> raw_alpha(int k, double t) const;
  double edge(const State& st, double tau) const;
  Polyline skeleton_at(int k, double tau, int track) const;
  void choose_instances(int k);
  void add_ripple_instances(const Ripples& r, double age, double weight,
                            std::vector<StrokeInstance>& out) const;
};

}  // namespace inkflow
