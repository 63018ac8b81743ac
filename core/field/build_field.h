// The whole flow-field builder (TVCG 2016 Sec. 4.3, 4.4, 5.1–5.3): data-driven
// initial field -> singularities and circulating regions -> Navier–Stokes
// steady state driven by the initial field round the obstacles -> harmonic
// whirls blended in -> tensor smoothing of the streaming region -> Laplacian
// smoothing of the remaining creases.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/field/harmonic_whirl.h"
#include "core/field/initial_field.h"
#include "core/field/laplacian_smoothing.h"
#include "core/field/singularities.h"
#include "core/field/stable_fluids.h"
#include "core/field/tensor_smoothing.h"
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
  nlohmann::json to_json() const;
  /// Options from JSON of to_json()'s shape: keys present replace the
  /// defaults of *this. Types and keys must already be checked (see
  /// check_against_schema); bad values (grid < 2, zero direction, unknown
  /// relation) throw InputError naming source.
  FieldOptions with_json(const nlohmann::json& j, const std::string& source) const;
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

/// Builds the field. strokes: painting pixels; region: the flow region
/// rectangle (painting pixels); obstacle_mask: painting-sized CV_8UC1 (non-zero
/// = obstacle) or empty. Scribbles and moving objects drive the Navier–Stokes
/// stage (Sec. 5.1). Progress goes to progress.
FieldResult build_field(const StrokeSet& strokes, const Rect& region, const cv::Mat& obstacle_mask,
                        const std::vector<Scribble>& scribbles, const FieldOptions& options,
                        ProgressSink& progress);

/// Painting-sized obstacle mask from the stroke set's ink masses (their outlines filled).
cv::Mat obstacle_mask_from_strokes(const StrokeSet& strokes);

}  // namespace inkflow
