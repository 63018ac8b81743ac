// The data-driven initial field (TVCG 2016 Sec. 4.3): stroke flow paths are
// sampled onto the grid, each cell with samples takes their weighted mean
// direction (turned by the user's stroke/flow relation and oriented by the
// global flow direction) and a strength from the local stroke statistics, and
// the cells without samples are filled by propagating their known neighbours.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

/// How the water moves relative to the strokes that draw it.
enum class StrokeRelation { kParallel, kPerpendicular };
std::string to_string(StrokeRelation r);
/// Parses "parallel" / "perpendicular"; throws InputError naming source.
StrokeRelation parse_relation(const std::string& text, const std::string& source);

struct InitialFieldOptions {
  int samples_per_stroke = 0;  ///< N_sample along each flow path; 0 = one per cell of its length
  double circle_radius = 4.0;  ///< N_cell: radius (cells) of the statistics circle
  double splat_radius = 3.0;   ///< each sample reaches the cells within this radius (cells)
  double known_weight = 0.05;  ///< cells with less sample weight than this are filled
  /// Sample directions are symmetric chords of the flow path at least this
  /// fraction of the stroke long each side (and at least half a wavelength).
  double chord_fraction = 0.3;
  double strength_scale = 1.0;  ///< S_field: mean speed of the field, painting pixels per frame
  double min_strength = 0.3;    ///< strength clamp, in units of S_field
  double max_strength = 2.5;
  int max_fill_iterations = 10000;  ///< propagation sweeps for the unknown cells
  /// The filled cells (no stroke samples) take their direction from the
  /// propagation and S_field as their strength, which relax_sweeps then blends
  /// into the strokes' own. Propagated as it is, the strength of open water is
  /// that of the strokes' fringe cells, where the splat's falloff leaves little
  /// sample weight and the density clamps at min_strength: on Lan Ying's lake
  /// the field's median speed was 0.30 S_field (0.65 with this), and on Wang
  /// Ximeng's 0.29 with four strokes found against 1.00 with none. false = the
  /// propagated strength.
  bool fill_at_s_field = true;
  /// Gauss–Seidel sweeps that then relax the filled cells to the mean of their
  /// neighbours (a membrane between the strokes instead of flat patches).
  int relax_sweeps = 60;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("samples_per_stroke", samples_per_stroke,
      {"", Range::at_least(0),
       "N_sample along each flow path; 0 = one per cell of its length (Sec. 4.3)"});
    v("circle_radius", circle_radius,
      {"cells", Range::above(0), "N_cell: radius of the statistics circle"});
    v("splat_radius", splat_radius,
      {"cells", Range::above(0), "each sample reaches the cells within this radius"});
    v("known_weight", known_weight,
      {"", Range::at_least(0), "cells with less sample weight than this are filled"});
    v("relax_sweeps", relax_sweeps,
      {"", Range::at_least(0),
       "Gauss-Seidel sweeps relaxing the filled cells to their neighbours' mean"});
    v("chord_fraction", chord_fraction,
      {"", Range::between(0, 1),
       "sample directions are chords at least this fraction of the stroke long each side"});
    v("strength_scale", strength_scale,
      {"px/frame", Range::above(0), "S_field: mean speed of the field"});
    v("min_strength", min_strength, {"S_field", Range::at_least(0), "strength clamp, low"});
    v("max_strength", max_strength, {"S_field", Range::above(0), "strength clamp, high"});
    v("max_fill_iterations", max_fill_iterations,
      {"", Range::at_least(0), "propagation sweeps for the unknown cells"});
    v("fill_at_s_field", fill_at_s_field,
      {"", Range::any(),
       "cells without stroke samples move at S_field in their propagated direction (false = "
       "the propagated strength, that of the strokes' fringe)"});
    v.rule(max_strength >= min_strength, "max_strength", "must be >= min_strength");
  }
};

struct InitialField {
  FlowGrid field;  ///< oriented velocity, painting pixels per frame; 0 in solid cells
  /// The same directions as an orientation (line) field: (cos 2a, sin 2a) per
  /// cell, a = direction angle, before orientation. Filled like field.
  FlowGrid axial;
  std::vector<unsigned char> known;  ///< 1 where strokes put samples
  std::vector<float> samples;        ///< sample weight per cell
};

/// Builds the initial field.
/// strokes: the extracted strokes (painting pixels); grid: nx x ny over region;
/// solid: rasterize_obstacles result (1 = obstacle cell, size nx * ny, may be
/// empty); direction: V_global (any length > 0); relation: parallel strokes run
/// along the flow, perpendicular ones across it (ripple crests). Each stroke is
/// oriented as a whole by V_global (the sign that makes its flow path run
/// most along V_global), so strokes curving round a rock keep one direction.
/// Strength per known cell: S_field * density * (1 + variation) * (1 + osc),
/// each factor measured over the N_cell circle and divided by its mean over the
/// known cells (density = sample weight per cell; variation = 1 - resultant
/// length of the axial directions, in [0, 1]; osc = mean oscillation
/// magnitude / mean width of the strokes sampled there), then normalised so its
/// mean is S_field and clamped to [min_strength, max_strength] * S_field.
/// Cells without samples take their direction from their neighbours
/// (propagate_fill) and, with fill_at_s_field, the strength S_field; then
/// relax_sweeps blend them into the strokes' cells (relax_fill).
InitialField build_initial_field(const std::vector<SkeletalStroke>& strokes, int nx, int ny,
                                 const Rect& region, const std::vector<unsigned char>& solid,
                                 const Vec2& direction, StrokeRelation relation,
                                 const InitialFieldOptions& options = {});

/// Fills the cells with known == 0 (and not solid) of a field by repeatedly
/// giving each the mean of its known 8-neighbours (Sec. 4.3). In place.
void propagate_fill(FlowGrid& field, std::vector<unsigned char> known,
                    const std::vector<unsigned char>& solid, int max_iterations);

/// Gauss–Seidel sweeps setting every cell that is neither fixed nor solid to
/// the mean of its non-solid 8-neighbours. In place.
void relax_fill(FlowGrid& field, const std::vector<unsigned char>& fixed,
                const std::vector<unsigned char>& solid, int sweeps);

}  // namespace inkflow
