// Singular points (TVCG 2016 Sec. 4.4): the Poincaré index on the grid finds
// singular points, which are classified as centres/foci, saddles and nodes.
// Circulating regions round the centres: core/field/circulating_regions.h;
// whirls from painted arcs: core/field/arc_strokes.h.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

enum class SingularityKind { kCentre, kFocus, kNode, kSaddle };
std::string to_string(SingularityKind k);

struct Singularity {
  Vec2 position;  ///< painting pixels
  SingularityKind kind = SingularityKind::kCentre;
  int index = 1;  ///< Poincaré index (+1 centre/focus/node, -1 saddle)
};

/// a wrapped into (-period/2, period/2].
double wrap_angle(double a, double period);

/// The field smoothed by a separable Gaussian of sigma cells (edges renormalised).
FlowGrid gaussian_smooth(const FlowGrid& field, double sigma);

/// Poincaré index of the loop through the 2 x 2 cells with top-left (i, j):
/// the winding of the field's angle round the loop / 2 pi. For an axial
/// (orientation) field, pass axial = true and the (cos 2a, sin 2a) grid: the
/// winding of a, which may be a half-integer.
double poincare_index(const FlowGrid& field, int i, int j, bool axial = false);

struct SingularityOptions {
  double smoothing = 1.5;       ///< Gaussian sigma (cells) applied before the index
  double merge_distance = 3.0;  ///< detections closer than this (cells) are one point
  double ring_radius = 3.0;     ///< radius (cells) of the ring used to classify

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("smoothing", smoothing,
      {"cells", Range::at_least(0), "Gaussian applied before the Poincare index (Sec. 4.4)"});
    v("merge_distance", merge_distance,
      {"cells", Range::at_least(0), "detections closer than this are one point"});
    v("ring_radius", ring_radius,
      {"cells", Range::above(0), "radius of the ring used to classify"});
  }
};

/// Finds and classifies the +-1 singular points of a field. axial: the field
/// is an orientation field (see InitialField::axial). Classification looks at
/// the angle between the field and the radial direction on a ring round the
/// point: tangential = centre, radial = node, in between = focus; index -1 =
/// saddle. Solid cells are skipped.
std::vector<Singularity> find_singularities(const FlowGrid& field, bool axial,
                                            const std::vector<unsigned char>& solid,
                                            const SingularityOptions& options = {});

}  // namespace inkflow
