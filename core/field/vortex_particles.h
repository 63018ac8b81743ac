// Vortex particles (fluid simulation as a tool for painterly animation,
// "vortex particles"): particles of strength Γ_i force every cell of the
// fluid by ε u_vort(x), u_vort(x) = Σ_i Γ_i (-(y - y_i), x - x_i) / (r_i² +
// a²), the rotational form of a point vortex with a small core radius a (the
// paper's printed formula drops a sign; this one is the curl of a point
// vortex). In image coordinates (x right, y down) a positive Γ turns
// clockwise on screen. The particles are seeded pseudorandomly inside their
// region, kept fixed or advected by the flow, and pushed apart by r^-n
// repulsion between them and from the region's border.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

struct VortexParticle {
  Vec2 position;          ///< painting pixels
  double strength = 0.0;  ///< Γ, painting pixels² per frame (> 0: clockwise on screen)
};

struct VortexOptions {
  int count = 6;                    ///< particles per region
  double strength = 200.0;          ///< |Γ| of each particle, px²/frame
  bool mixed_signs = true;          ///< half the particles turn each way (else all clockwise)
  double epsilon = 0.05;            ///< ε: force per unit of u_vort, 1/frame
  double core_radius = 6.0;         ///< a, pixels: the core that keeps u_vort finite
  bool advect = true;               ///< particles move with the flow (else fixed)
  double repulsion = 400.0;         ///< strength of the r^-n push between particles, px^(n+1)/frame
  double repulsion_power = 2;       ///< n
  double border_repulsion = 400.0;  ///< the same push away from the region's border
  std::uint64_t seed = 1;           ///< the particles' places and signs
  /// Particles placed by hand (the paint config's region "particles", issue
  /// 17's editor): when given, they are the region's particles (those inside
  /// it) instead of count pseudorandom ones. Not a schema key: a list.
  std::vector<VortexParticle> particles;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("count", count, {"", Range::between(0, 10000), "vortex particles per region"});
    v("strength", strength, {"px^2/frame", Range::at_least(0), "|Gamma| of each particle"});
    v("mixed_signs", mixed_signs, {"", {}, "half the particles turn each way (else clockwise)"});
    v("epsilon", epsilon, {"1/frame", Range::at_least(0), "force per unit of u_vort"});
    v("core_radius", core_radius, {"px", Range::above(0), "core radius keeping u_vort finite"});
    v("advect", advect, {"", {}, "particles move with the flow (else fixed)"});
    v("repulsion", repulsion,
      {"", Range::at_least(0), "strength of the r^-n push between particles"});
    v("repulsion_power", repulsion_power, {"", Range::between(0.5, 8), "n of the r^-n push"});
    v("border_repulsion", border_repulsion,
      {"", Range::at_least(0), "the r^-n push away from the region's border"});
    v("seed", seed, {"", {}, "the particles' places and signs"});
  }
};

/// u_vort at x (painting pixels): Σ Γ_i (-(y - y_i), x - x_i) / (r_i² + a²),
/// px per frame.
Vec2 vortex_velocity(const std::vector<VortexParticle>& particles, const Vec2& x,
                     double core_radius);

/// ε u_vort at every cell centre of the grid (a body force, px/frame²).
FlowGrid vortex_force(const std::vector<VortexParticle>& particles, int nx, int ny,
                      const Rect& region, double epsilon, double core_radius);

/// count particles at pseudorandom places inside mask (CV_8UC1, non-zero =
/// the region), from options.seed; signs alternate when mixed_signs. An
/// empty mask gives none. With options.particles given: those inside mask.
std::vector<VortexParticle> seed_vortex_particles(const cv::Mat& mask,
                                                  const VortexOptions& options);

/// One step of dt frames: each particle moves with the flow (when advected)
/// plus its repulsion from the others and from the border of mask, and is
/// kept inside mask. border_distance: cv::distanceTransform of mask (CV_32F,
/// pixels to the border; computed once by the caller); the border's push
/// is border_repulsion / d^n along its gradient.
void step_vortex_particles(std::vector<VortexParticle>& particles, const FlowGrid& flow,
                           const cv::Mat& border_distance, const cv::Mat& mask, double dt,
                           const VortexOptions& options);

}  // namespace inkflow
