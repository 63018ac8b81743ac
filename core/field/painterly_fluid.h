// The fluid field of a painterly region (fluid simulation as a tool for
// painterly animation): stable fluids (core/field/stable_fluids.h) started
// from seeded, smoothed random velocity (and a driving field when given),
// with vorticity confinement f = ε h (N × ω) — ε from 0 up, ε = 8 breaking
// the flow into many small vortices — and optionally vortex particles
// (core/field/vortex_particles.h) forcing it, the region's border a
// no-penetration barrier or ignored (the flow runs on "behind" the other
// regions and only the region's part is used).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "core/field/flow_grid.h"
#include "core/field/stable_fluids.h"
#include "core/field/vortex_particles.h"
#include "core/options_schema.h"

namespace inkflow {

struct PainterlyFluidOptions {
  double epsilon = 2.0;     ///< ε of the vorticity confinement
  double viscosity = 0.05;  ///< px²/frame (vortex particles want more: they add energy)
  int steps = 40;           ///< simulation steps
  double noise = 2.0;       ///< initial random speed, px/frame
  double noise_scale = 24;  ///< correlation length of the initial noise, px
  double drive_rate = 0.0;  ///< relaxation towards the driving field (0 = none), 1/frame
  bool barrier = true;      ///< the region's border stops the flow (else ignored)
  std::uint64_t seed = 1;   ///< the initial noise

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("epsilon", epsilon, {"", Range::between(0, 50), "vorticity confinement strength"});
    v("viscosity", viscosity, {"px^2/frame", Range::at_least(0), "kinematic viscosity"});
    v("steps", steps, {"", Range::between(0, 100000), "simulation steps"});
    v("noise", noise, {"px/frame", Range::at_least(0), "initial random speed"});
    v("noise_scale", noise_scale,
      {"px", Range::above(0), "correlation length of the initial noise"});
    v("drive_rate", drive_rate,
      {"1/frame", Range::between(0, 1), "relaxation towards the driving field (0 = none)"});
    v("barrier", barrier, {"", {}, "the region's border stops the flow (else ignored)"});
    v("seed", seed, {"", {}, "the initial noise"});
  }
};

/// A region's fluid over time (painterly animation, issue 16): made as
/// painterly_fluid_field starts it, then stepped once per frame. Not
/// copyable (owns the solver).
class PainterlyFluid {
 public:
  /// As painterly_fluid_field, without the steps.
  PainterlyFluid(const cv::Mat& mask, int nx, int ny, const Rect& region,
                 const PainterlyFluidOptions& options, const FlowGrid* drive = nullptr,
                 const VortexOptions* vortices = nullptr);
  ~PainterlyFluid();
  PainterlyFluid(const PainterlyFluid&) = delete;
  PainterlyFluid& operator=(const PainterlyFluid&) = delete;

  /// One step of one frame: the vortex particles' force, the solver's step,
  /// then the particles move (when advected).
  void step();
  /// The velocity at the cell centres, px/frame; 0 outside the mask.
  FlowGrid field() const;
  /// A new mask (a region re-grown or read for this frame; same size): the
  /// solver is rebuilt on its solids from the current velocity (projected),
  /// the particles pushed back inside. No-op when the solids are the same.
  void set_mask(const cv::Mat& mask);

  /// The state a checkpoint holds: face velocities, pressure, particles.
  struct State {
    std::vector<float> u, v, p;
    std::vector<VortexParticle> particles;
  };
  State state() const;
  /// Restores a state() of a fluid made with the same arguments.
  /// INKFLOW_CHECKs the sizes.
  void set_state(const State& state);
  const std::vector<VortexParticle>& particles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The region's fluid field on nx x ny cells over region (painting
/// pixels). mask: CV_8UC1 painting-sized, non-zero = the region. drive:
/// optional cell-centred driving field of the same grid (e.g. the region's
/// RBF field). vortices: optional vortex particles (seeded inside the mask,
/// advected each step when their options say so). Cells outside the mask
/// are 0 in the result.
FlowGrid painterly_fluid_field(const cv::Mat& mask, int nx, int ny, const Rect& region,
                               const PainterlyFluidOptions& options,
                               const FlowGrid* drive = nullptr,
                               const VortexOptions* vortices = nullptr);

}  // namespace inkflow
