// Painterly stroke animation (issue 16; the painterly animation papers and
// Olsen & Maxwell's fluid warping, 3.7.1): each frame every stroke is
// advected by its region's motion (a fluid's velocity, or the optical flow
// between consecutive video frames), a stroke crossing into another region
// fades out while one with the new region's values fades in, the density
// control (core/painterly/density_control.h) deletes one of every too-close
// pair and fills every too-large triangle, new and deleted strokes fade in
// and out over K frames, and a stroke keeps its colour until the squared
// difference to the image's colour under it exceeds its region's threshold.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/field/horn_schunck.h"
#include "core/painterly/brush_strokes.h"
#include "core/painterly/density_control.h"

namespace inkflow {

/// The animation settings of a paint config (`"animation": {...}`).
struct StrokeAnimationOptions {
  /// strokes: regions move by their fields (fluid) or the video's optical
  /// flow; warp: Olsen & Maxwell's fluid warping (every region a fluid, the
  /// image and its edges warped along the field each frame).
  std::string mode = "strokes";
  int fade_frames = 16;      ///< K: a new or deleted stroke fades in / out over K frames
  double fluid_speed = 1.0;  ///< a fluid's velocity is scaled by this to move strokes
  double max_speed = 8.0;    ///< a stroke moves at most this far in one frame, px
  DensityOptions density;    ///< the Delaunay density control
  bool retrace = true;       ///< strokes that moved re-trace their spines (else their spines move)
  /// A re-traced spine is approached by this fraction a frame (1 = at once):
  /// its shape eases into a changing field instead of jumping.
  double spine_relax = 0.05;
  /// A still's unmoving regions are drawn over its moving ones, so fluid
  /// strokes never move over them (frame 0 then differs from the still
  /// painting's drawing order near their borders).
  bool still_on_top = true;
  /// A still's unmoving regions show only their own strokes: moving strokes
  /// are cut at those regions' borders (and none is born in them after the
  /// first frame), so their pixels never change from frame to frame.
  bool still_clip = true;
  /// A video's non-fluid regions move by Horn–Schunck optical flow between
  /// consecutive frames, computed on copies at most flow_width wide.
  HornSchunckOptions optical_flow;
  int flow_width = 160;  ///< px (the field grids have cells of a few px)
  /// Speeds are soft-thresholded by this, px/frame (0 = off: the
  /// flow_still_grey test stills a compressed video's noise without slowing
  /// what really moves).
  double flow_deadzone = 0.0;
  /// Where consecutive frames hardly differ (their absolute difference,
  /// Gaussian-smoothed with σ 2 px on the flow_width copies, mean over
  /// channels) nothing moved: the optical flow is scaled by 0 below this
  /// and ramps linearly to full at 4 times it, grey levels (0 = off).
  double flow_still_grey = 0.75;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v.choice("mode", mode, {"strokes", "warp"},
             {"", {}, "strokes: fields and optical flow move the strokes; warp: fluid warping"});
    v("fade_frames", fade_frames,
      {"frames", Range::between(1, 1000), "K: new and deleted strokes fade over K frames"});
    v("fluid_speed", fluid_speed,
      {"", Range::between(0, 1000), "a fluid's velocity is scaled by this to move strokes"});
    v("max_speed", max_speed,
      {"px/frame", Range::above(0), "a stroke moves at most this far in one frame"});
    v("density", density, {"", {}, "Delaunay density control"});
    v("retrace", retrace, {"", {}, "strokes that moved re-trace their spines"});
    v("spine_relax", spine_relax,
      {"", Range::between(0.01, 1), "a re-traced spine is approached by this fraction a frame"});
    v("still_on_top", still_on_top,
      {"", {}, "a still's unmoving regions are drawn over its moving ones"});
    v("still_clip", still_clip,
      {"", {}, "a still's unmoving regions show only their own strokes, never changing"});
    v("optical_flow", optical_flow, {"", {}, "Horn-Schunck flow of a video's non-fluid regions"});
    v("flow_width", flow_width,
      {"px", Range::between(16, 100000), "optical flow on copies at most this wide"});
    v("flow_deadzone", flow_deadzone,
      {"px/frame", Range::at_least(0), "optical flow speeds are soft-thresholded by this"});
    v("flow_still_grey", flow_still_grey,
      {"grey", Range::between(0, 255),
       "optical flow is stilled where consecutive frames differ less (full at 4x)"});
  }
};

/// A stroke over time: the painted stroke plus what the animation keeps.
struct AnimatedStroke {
  BrushStroke stroke;    ///< its alpha is the fade; its age counts frames alive
  cv::Vec3f base;        ///< the image colour it was last coloured with (BGR, [0, 1])
  int fade = 0;          ///< +1 fading in, -1 fading out (deleted), 0 steady
  std::uint64_t id = 0;  ///< unique over the run; keys the stroke's random draws
};

/// How one region moves this frame.
struct RegionMotion {
  FlowGrid grid;  ///< when not empty: the velocity, px/frame (cell-centred, bilinear)
  cv::Mat dense;  ///< else when not empty: CV_32FC2 painting-sized flow, px/frame
                  ///< (neither: the region's strokes stay still)
  bool moving() const { return grid.size() > 0 || !dense.empty(); }
  /// The velocity at p (painting pixels), px/frame.
  Vec2 at(const Vec2& p) const;
};

/// One frame's inputs, all painting-sized.
struct StrokeFrame {
  cv::Mat image;                     ///< CV_8UC3: the colours (in warp mode, the warped image)
  cv::Mat labels;                    ///< CV_32S region ids
  cv::Mat cleaned;                   ///< CV_32F cleaned Sobel values (clipping)
  std::vector<FlowGrid> fields;      ///< per region: the field spines follow
  std::vector<RegionMotion> motion;  ///< per region: how its strokes move
  std::vector<StrokeStyle> styles;   ///< per region
  std::vector<double> recolour_ssd;  ///< per region: the colour-coherence threshold
};

/// What one frame changed, for tests and progress.
struct StrokeFrameReport {
  int advected = 0, crossed = 0, removed = 0, inserted = 0, recoloured = 0, faded_out = 0;
};

/// old_spine moved rate of the way to traced (both resampled to the same
/// number of points at equal arc length, nearer ends paired); traced itself
/// when rate >= 1 or either has fewer than 2 points.
Polyline relax_spine(const Polyline& old_spine, const Polyline& traced, double rate);

/// The strokes of a run. Deterministic: every draw comes from the seed, the
/// frame and the stroke's id.
class StrokeAnimation {
 public:
  /// strokes: the first frame's painting (drawing order), all steady at
  /// alpha 1. seed: the run's.
  StrokeAnimation(std::vector<BrushStroke> strokes, const StrokeAnimationOptions& options,
                  std::uint64_t seed);
  /// The first frame's density control, applied at once: the losers of
  /// close pairs are dropped and the new strokes drawn at full alpha (so a
  /// still's unmoving regions never change after the first frame).
  /// Repeated until nothing changes or options.density.max_rounds.
  void settle(const StrokeFrame& frame);
  /// Steps to the next frame: advect, cross regions, density control,
  /// fades, colour coherence, re-trace. The frame's region count must cover
  /// every stroke's region.
  StrokeFrameReport step(const StrokeFrame& frame);
  /// The strokes to draw, in order (alpha > 0).
  const std::vector<AnimatedStroke>& strokes() const { return strokes_; }
  /// Frames stepped so far.
  int frame() const { return frame_; }
  /// The strokes that count for density (not fading out): their centres.
  std::vector<Vec2> live_centres() const;

  /// Checkpoints: the whole state, and a run made from it steps on identically.
  struct State {
    std::vector<AnimatedStroke> strokes;
    int frame = 0;
    std::uint64_t next_id = 0;
  };
  State state() const { return {strokes_, frame_, next_id_}; }
  void set_state(State state);

 private:
  StrokeAnimationOptions o_;
  std::uint64_t seed_;
  std::vector<AnimatedStroke> strokes_;
  int frame_ = 0;
  std::uint64_t next_id_ = 0;

  AnimatedStroke new_stroke(const Vec2& centre, int region, const StrokeFrame& frame,
                            const cv::Vec3f& base);
};

/// The image warped one frame along flow (Olsen & Maxwell 3.7.1): each
/// pixel x takes image(x - flow(x)), bilinear, edges replicated. image:
/// CV_8UC3 or CV_32F(C1/C3); flow: CV_32FC2 of its size, px/frame.
cv::Mat warp_along_flow(const cv::Mat& image, const cv::Mat& flow);

/// The regions' grids as one dense flow (CV_32FC2 of labels' size): each
/// pixel takes the grid of its region (bilinear), 0 where its region has
/// none.
cv::Mat dense_flow(const cv::Mat& labels, const std::vector<const FlowGrid*>& grids);

}  // namespace inkflow
