// The whole flow-field builder (TVCG 2016 Sec. 4.3, 4.4, 5.1–5.3): data-driven
// initial field -> singularities and circulating regions -> Navier–Stokes
// steady state driven by the initial field round the obstacles -> harmonic
// whirls blended in -> tensor smoothing of the streaming region -> Laplacian
// smoothing of the remaining creases.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/field/arc_strokes.h"
#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/field/harmonic_whirl.h"
#include "core/field/initial_field.h"
#include "core/field/laplacian_smoothing.h"
#include "core/field/singularities.h"
#include "core/field/stable_fluids.h"
#include "core/field/tensor_smoothing.h"
#include "core/options_schema.h"
#include "core/progress.h"
#include "core/stroke.h"

namespace inkflow {

/// FluidOptions for building a steady field: vorticity_epsilon 0.05,
/// viscosity 0.5 px^2/frame, drive_rate 1 (each step re-imposes the data-driven
/// field, so the steady state is close to its projection round the obstacles).
FluidOptions steady_fluid_options();

struct FieldOptions {
  int nx = 256;              ///< grid cells across the region
  int ny = 256;              ///< grid cells down the region
  Vec2 direction{1.0, 0.0};  ///< V_global, the main flow direction (x right, y down)
  StrokeRelation relation = StrokeRelation::kParallel;
  bool whirls = true;         ///< detect and synthesise circulating regions ("auto")
  bool navier_stokes = true;  ///< run the steady-state Navier–Stokes stage
  bool tensor_smoothing = true;
  bool laplacian_smoothing = true;
  /// Banks (obstacles that run out of the region) bend the flow only within
  /// this distance (painting pixels): there the flow's component into the bank
  /// fades to 0 at it. As walls of the projection they would turn the whole
  /// stream to run along them, against what the strokes far from them say.
  /// 0 = banks are walls like rocks.
  double bank_layer = 16.0;
  /// The initial field's strength (Sec. 4.3) scales the final speeds instead of
  /// driving the solver: the solver is driven by its directions at speed
  /// S_field, and each cell's final speed is multiplied by strength / S_field
  /// (the painter's energy on top of the physical speed-up round rocks). A
  /// non-uniform drive would make the projection bend the stream to even out
  /// its speed. false = drive with the full initial field.
  bool strength_after_projection = true;
  /// The global speed (issue 17's slider): every final velocity, whirls
  /// included, is multiplied by this.
  double speed = 1.0;
  double steady_tolerance = 1e-3;  ///< pixels per frame per step
  int max_steps = 400;
  InitialFieldOptions initial;
  SingularityOptions singularities;
  CirculationOptions circulation;
  ArcOptions arcs;
  /// The steady-state field is built with little confinement and some
  /// viscosity, so it settles instead of churning (animation may use more).
  FluidOptions fluid = steady_fluid_options();
  WhirlOptions whirl;
  TensorSmoothingOptions tensor;
  LaplacianSmoothingOptions laplacian;

  /// The options as JSON (options_to_json).
  nlohmann::json to_json() const { return options_to_json(*this); }
  /// Options from JSON (options_from_json): keys present replace those of
  /// *this; unknown keys, wrong types and bad values (grid outside 2..4096,
  /// zero direction, unknown relation) throw InputError naming source and
  /// the key (and its line, with a document). The direction is normalised.
  FieldOptions with_json(const nlohmann::json& j, const OptionsSource& source) const {
    return options_from_json(j, source, *this);
  }
  void after_read() { direction = normalized(direction); }

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v.pair("grid", nx, ny,
           {"cells", Range::between(2, 4096), "grid cells across and down the region"});
    v.pair("direction", direction.x, direction.y,
           {"", {}, "V_global, the main flow direction (x right, y down)"});
    v.rule(direction.x != 0 || direction.y != 0, "direction", "must be a non-zero vector");
    v.choice("relation", relation,
             {{"parallel", StrokeRelation::kParallel},
              {"perpendicular", StrokeRelation::kPerpendicular}},
             {"", {}, "strokes drawn along the flow or across it"});
    v.choice("whirls", whirls, {{"auto", true}, {"none", false}},
             {"", {}, "detect and synthesise circulating regions"});
    v("navier_stokes", navier_stokes,
      {"", {}, "run the steady-state Navier-Stokes stage (Sec. 5.1)"});
    v.group("smooth", [&](auto& g) {
      g("tensor", tensor_smoothing, {"", {}, "tensor smoothing of the streaming region"});
      g("laplacian", laplacian_smoothing, {"", {}, "Laplacian smoothing of the creases"});
    });
    v("bank_layer", bank_layer,
      {"px", Range::at_least(0),
       "banks bend the flow only within this distance (0 = walls like rocks)"});
    v("strength_after_projection", strength_after_projection,
      {"",
       {},
       "the initial field's strength scales the final speeds instead of driving the solver"});
    v("speed", speed,
      {"", Range::between(0, 20), "global speed: every final velocity is multiplied by this"});
    v("steady_tolerance", steady_tolerance,
      {"px/frame", Range::above(0), "the steady state is reached below this change per step"});
    v("max_steps", max_steps,
      {"", Range::between(0, 100000), "largest number of Navier-Stokes steps"});
    v("initial", initial, {"", {}, "data-driven initial field (Sec. 4.3)"});
    v("singularities", singularities, {"", {}, "singular points (Sec. 4.4)"});
    v("circulation", circulation, {"", {}, "circulating regions (Sec. 4.4)"});
    v("arcs", arcs, {"", {}, "whirls from painted arcs"});
    v("fluid", fluid, {"", {}, "the steady-state solver"});
    v("whirl", whirl, {"", {}, "harmonic whirls (Sec. 5.2)"});
    v("tensor", tensor, {"", {}, "tensor smoothing (Sec. 5.3)"});
    v("laplacian", laplacian, {"", {}, "Laplacian smoothing (Sec. 5.3)"});
  }
};

struct FieldResult {
  FlowGrid field;                                  ///< the final field over the region
  InitialField initial;                            ///< stage 1
  std::vector<unsigned char> solid;                ///< obstacle cells
  std::vector<unsigned char> banks;                ///< the obstacle cells that belong to banks
  std::vector<Singularity> initial_singularities;  ///< of the initial orientation field
  std::vector<CirculatingRegion> regions;          ///< F_circulate
  std::vector<Singularity> singularities;          ///< of the final field
  int fluid_steps = 0;
  LaplacianSmoothingReport laplacian;
  nlohmann::json to_json() const;  ///< everything but the grids
};

/// What a user adds to the field by hand (Sec. 5.1–5.2; issue 17's editor):
/// scribbles that drive the Navier–Stokes stage, whirls and radiant centres
/// placed at will (added to those found, even with "whirls": "none"), and
/// where the water is frozen (its velocity 0).
struct FieldEdits {
  FieldEdits() = default;
  /// Scribbles only (what `inkflow field --scribble` gives).
  FieldEdits(std::vector<Scribble> s) : scribbles(std::move(s)) {}  // NOLINT: implicit
  std::vector<Scribble> scribbles;
  std::vector<CirculatingRegion> whirls;  ///< painting pixels
  cv::Mat freeze;                         ///< painting-sized CV_8UC1, non-zero = frozen; or empty
};

/// Builds the field. strokes: painting pixels; region: the flow region
/// rectangle (painting pixels); obstacle_mask: painting-sized CV_8UC1 (non-zero
/// = obstacle) or empty. Scribbles and moving objects drive the Navier–Stokes
/// stage (Sec. 5.1); hand-placed whirls join the circulating regions (Sec.
/// 5.2); cells under a scribble keep its direction and speed through the
/// smoothing (Sec. 5.3); frozen cells end at 0; every speed is multiplied by
/// options.speed. Progress goes to progress.
FieldResult build_field(const StrokeSet& strokes, const Rect& region, const cv::Mat& obstacle_mask,
                        const FieldEdits& edits, const FieldOptions& options,
                        ProgressSink& progress);

/// The field of one painting built again and again while its edits change
/// (issue 17: live editing). The stages that depend only on the strokes, the
/// obstacles and stage-1 options (the initial field, its singularities and
/// circulating regions, the drive) are computed once by the constructor;
/// each build() runs the Navier–Stokes stage, from the previous build's
/// velocity when warm (a small edit then settles in a few steps), and the
/// stages after it. build(edits, o) cold is exactly build_field(..., edits, o).
class FieldBuilder {
 public:
  /// Arguments as build_field's.
  FieldBuilder(const StrokeSet& strokes, const Rect& region, const cv::Mat& obstacle_mask,
               const FieldOptions& options, ProgressSink& progress);
  /// Whether options share this builder's stage-1 options (grid,
  /// direction, relation, whirl detection, initial, singularities,
  /// circulation, arcs, strength_after_projection): only such options can be built.
  bool compatible(const FieldOptions& options) const;
  /// The field with edits. warm: start the solver from the previous build's
  /// velocity; max_steps >= 0 caps its steps (-1: options.max_steps).
  FieldResult build(const FieldEdits& edits, const FieldOptions& options, ProgressSink& progress,
                    bool warm = false, int max_steps = -1);

 private:
  Rect region_;
  nlohmann::json key_;
  FieldResult base_;  ///< stage 1
  std::vector<unsigned char> walls_;
  FlowGrid drive_;
  std::vector<float> strength_;
  FlowGrid last_;  ///< the previous build's solver velocity
};

/// Painting-sized obstacle mask from the stroke set's ink masses (their outlines filled).
cv::Mat obstacle_mask_from_strokes(const StrokeSet& strokes);

}  // namespace inkflow
