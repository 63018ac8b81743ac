// Dynamic objects (TVCG 2016 Sec. 5.1): a boat moving along its path pushes
// the water. The push is the paper's force F_dynamic = S_dynamic (v_boat - u)
// over the boat's footprint, added to the stable-fluids solver, which runs
// one step per frame, so the water ahead of the boat is pushed aside and
// closes in behind it. The strokes follow their tracks in the steady field;
// the boat's effect is the difference between two solvers in lockstep (one
// with the boat, one without), which carries the strokes aside: a
// displacement field D, advected with the water and relaxing back, moves
// every drawn skeleton point p to p + D(p), so the strokes part around the
// boat and come together again behind it.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/animation/stroke_timeline.h"
#include "core/field/flow_grid.h"
#include "core/field/stable_fluids.h"
#include "core/options_schema.h"

namespace inkflow {

/// A moving object of the scene.
struct Boat {
  Polyline path;       ///< the boat's centre follows it, painting pixels (>= 2 points)
  double speed = 1.0;  ///< painting pixels per frame along the path (> 0)
  double radius = 20;  ///< where it pushes the water (the solver's force), painting pixels
  /// Its outline at its painted place (closed polygon, painting pixels): the
  /// strokes part round it; empty = round the disc of radius.
  Polyline outline;
  Vec2 painted_centre;  ///< where the painting shows it (its outline's centroid)
  double start = 0;     ///< frames: it waits at its painted place until then
  bool loop = true;     ///< wrap to the path's start at its end (else stop at the end)
};

/// Where a boat is at a frame.
struct BoatPose {
  Vec2 centre;         ///< painting pixels
  Vec2 velocity;       ///< painting pixels per frame
  double opacity = 1;  ///< [0, 1]: open paths fade in at their start and out at their end
  /// The translation from the painted place, painting pixels.
  Vec2 offset;
};

/// The kinematics of one boat: at frame 0 it is at its painted place (its
/// painted centre's foot on the path, the path shifted to pass through it);
/// from its start frame on it moves along the path at its speed. With loop,
/// an open path wraps from its end to its start, the boat fading out and in
/// over fade_frames there, and a closed path (ends within 2 px) wraps without
/// fading; without, it stops at the end (an open path's end fades it out).
/// With loop_frames > 0 (the animation loops) the boat loops from frame 0
/// (start is ignored) and its speed is adjusted so a whole number of trips
/// fits the loop exactly (at least one).
class BoatMotion {
 public:
  BoatMotion(const Boat& boat, int loop_frames, double fade_frames);
  BoatPose at(double frame) const;
  /// Frames of one trip along the path.
  double trip_frames() const { return length_ / speed_; }
  /// The speed in force, pixels per frame.
  double speed() const { return speed_; }
  const Boat& boat() const { return boat_; }

 private:
  Boat boat_;
  Polyline path_;
  std::vector<double> arc_;
  double length_ = 0, speed_ = 1, start_ = 0, fade_ = 0, wait_ = 0;
  bool closed_ = false, loop_ = true, periodic_ = false;
  Vec2 shift_;
};

struct BoatWakeOptions {
  double strength =
      1.0;  ///< S_dynamic per frame: 1 = the water under the boat's centre moves with it
  double drive_rate = 0.1;         ///< the water's pull back to the steady field, per frame
  double vorticity_epsilon = 0.0;  ///< vorticity confinement in the wake (Fedkiw et al.)
  double return_frames = 60;       ///< displacements relax with this time constant, frames
  double fade_frames = 24;         ///< open paths: the boat fades in and out over this, frames
  /// The boats move the strokes within reach_inner radii of their centres,
  /// fading to nothing at reach_outer radii.
  double reach_inner = 4, reach_outer = 8;
  int max_cells = 128;  ///< the wake's grid: at most this many cells along the region's longer side
  /// With a loop, the wake is run for this many relaxation times before
  /// frame 0 (the boats moving as in the loop's end), so the last frame
  /// leads into frame 0.
  double warmup_relaxations = 4;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("strength", strength,
      {"", Range::between(0, 1),
       "S_dynamic per frame: 1 = the water under the boat's centre moves with it (Sec. 5.1)"});
    v("drive_rate", drive_rate,
      {"1/frame", Range::between(0, 1), "the water's pull back to the steady field"});
    v("vorticity_epsilon", vorticity_epsilon,
      {"", Range::between(0, 2), "vorticity confinement in the wake"});
    v("return_frames", return_frames,
      {"frames", Range::above(0), "displacements relax with this time constant"});
    v("fade_frames", fade_frames,
      {"frames", Range::at_least(0), "open paths: the boat fades in and out over this"});
    v("reach_inner", reach_inner,
      {"radii", Range::at_least(1), "the boats move the strokes within this many radii ..."});
    v("reach_outer", reach_outer, {"radii", Range::above(0), "... fading to nothing here"});
    v("max_cells", max_cells,
      {"cells", Range::between(16, 1024), "the wake's grid along the region's longer side"});
    v("warmup_relaxations", warmup_relaxations,
      {"", Range::between(0, 20), "with a loop, relaxation times run before frame 0"});
    v.rule(reach_outer > reach_inner, "reach_inner", "must be below reach_outer");
  }
};

/// The boats' wake over the field's region. Stateful: advance_to() runs the
/// solvers forward frame by frame (one step per frame); going back restarts
/// from the beginning, except with a loop, where the state is periodic and
/// any frame is reached going forward.
class BoatWake {
 public:
  /// field: the steady field (px/frame) the strokes follow; solid: its obstacle
  /// cells (field.nx * field.ny, may be empty); boats: >= 1; loop_frames as the
  /// timeline's (> 0: frames repeat after it). The state is that of frame 0.
  BoatWake(const FlowGrid& field, const std::vector<unsigned char>& solid, std::vector<Boat> boats,
           int loop_frames, const BoatWakeOptions& options = {});
  ~BoatWake();
  BoatWake(const BoatWake&) = delete;
  BoatWake& operator=(const BoatWake&) = delete;

  /// Runs the wake to frame floor(frame) (with a loop: modulo the loop).
  void advance_to(double frame);
  /// The current frame (with a loop: in [0, loop)).
  int frame() const;
  /// D at a painting point (pixels): where the water carried by the steady
  /// field to p has gone instead.
  Vec2 displacement(const Vec2& p) const;
  /// Moves every skeleton point of the instances by D.
  void displace(std::vector<StrokeInstance>& instances) const;
  /// The boats at a frame.
  BoatPose pose(int boat, double frame) const { return motion_[boat].at(frame); }
  /// The difference the boats make to the velocity (px/frame) on the wake's grid.
  const FlowGrid& perturbation() const { return delta_; }
  /// Frames run before frame 0.
  int warmup_frames() const { return warmup_; }

 private:
  FlowGrid steady_;  ///< the field the strokes follow (full resolution)
  BoatWakeOptions o_;
  std::vector<BoatMotion> motion_;
  int loop_ = 0, warmup_ = 0;
  long long t_ = 0;  ///< absolute frame (starts at -warmup)
  FlowGrid grid_;    ///< the wake's grid (velocities unused)
  std::vector<unsigned char> solid_;
  std::unique_ptr<FluidSolver> with_, without_;
  FlowGrid steady_w_;  ///< the steady field on the wake's grid
  FlowGrid disp_, delta_, scratch_;
  struct Footprint {
    Vec2 centre;
    double radius = 0;  ///< the disc when there is no outline
    Polyline outline;   ///< translated to the pose, empty = the disc
    Rect box;           ///< the outline's bounding box (integer, grown by 1 px)
  };
  std::vector<Footprint> footprints(long long frame) const;
  std::vector<Footprint> now_;  ///< at t_
  /// Moves p (painting pixels) radially out of a footprint towards its rim
  /// (plus a margin), by at most max_step px; true when it was inside.
  static bool push_out(const Footprint& f, Vec2& p, double max_step);
  void reset();
  void step();
};

}  // namespace inkflow
