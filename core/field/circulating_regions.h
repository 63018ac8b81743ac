// Circulating regions F_circulate (TVCG 2016 Sec. 4.4): discs grown round the
// centres of the orientation field (the rest is F_stream); strokes whose flow
// paths run round a centre inside one are labelled circulating, and each
// whirl's spin makes its side next to the main stream move with it.
#pragma once

#include <vector>

#include "core/field/flow_grid.h"
#include "core/field/singularities.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

/// A circulating region F_circulate: a disc round a centre.
struct CirculatingRegion {
  Vec2 centre;               ///< painting pixels
  double radius = 0;         ///< painting pixels
  int spin = 1;              ///< +1 clockwise on screen (y down), -1 counter-clockwise
  bool radiant = false;      ///< a node (ripples spreading from the centre) rather than a whirl
  std::vector<int> strokes;  ///< ids of the circulating strokes
  bool placed = false;       ///< placed by the user (an edit), not found in the painting
};

struct CirculationOptions {
  double tangential_cos = 0.5;  ///< |cos(field, radial)| below this counts as tangential
  double ring_fraction = 0.6;   ///< rings with at least this fraction tangential grow the region
  double min_radius_cells = 3;  ///< smaller regions are discarded
  double max_radius_cells = 60;
  double stroke_inside = 0.6;  ///< fraction of a flow path inside the region to be circulating
  /// Whirls only where painted arcs support them (issue 11): a circulating
  /// stroke's flow path must itself turn at least this far round the centre,
  /// a region needs min_strokes of them and min_radius pixels.
  double min_turn_deg = 30.0;
  int min_strokes = 2;
  double min_radius = 20.0;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("tangential_cos", tangential_cos,
      {"", Range::between(0, 1),
       "|cos(field, radial)| below this counts as tangential (Sec. 4.4)"});
    v("ring_fraction", ring_fraction,
      {"", Range::between(0, 1), "rings with at least this fraction tangential grow the region"});
    v("min_radius_cells", min_radius_cells,
      {"cells", Range::at_least(0), "smaller regions are discarded"});
    v("max_radius_cells", max_radius_cells,
      {"cells", Range::above(0), "regions stop growing here"});
    v("stroke_inside", stroke_inside,
      {"", Range::between(0, 1), "fraction of a flow path inside the region to be circulating"});
    v("min_turn_deg", min_turn_deg,
      {"deg", Range::between(0, 360),
       "a circulating stroke's flow path turns at least this far round the centre"});
    v("min_strokes", min_strokes, {"", Range::at_least(0), "circulating strokes a region needs"});
    v("min_radius", min_radius, {"px", Range::at_least(0), "smallest whirl radius"});
  }
};

/// Grows a circulating region round each centre of the axial field, labels the
/// circulating strokes (flow paths mostly inside it and running round it), and
/// chooses each whirl's spin so its side next to the main stream moves with the
/// stream (V_global): the stream side is the one away from the axis of the
/// nearest upstream obstacle (an eddy shed behind a rock), or, with none, the
/// side where the stream field is faster. obstacle_centres: painting pixels.
std::vector<CirculatingRegion> find_circulating_regions(
    const std::vector<Singularity>& singularities, const FlowGrid& axial, const FlowGrid& stream,
    const std::vector<SkeletalStroke>& strokes, const std::vector<Vec2>& obstacle_centres,
    const Vec2& direction, const CirculationOptions& options = {});

/// The spin under which the side of the whirl reg next to the main stream
/// moves with the stream (direction g, unit): the stream side is the one away
/// from the axis of the nearest upstream obstacle (obstacle_centres, painting
/// pixels), else the side where stream is faster. +1 clockwise on screen.
int stream_side_spin(const CirculatingRegion& reg, const FlowGrid& stream,
                     const std::vector<Vec2>& obstacle_centres, const Vec2& g);

/// Cell mask (1 = inside some circulating region).
std::vector<unsigned char> circulating_mask(const FlowGrid& grid,
                                            const std::vector<CirculatingRegion>& regions);

}  // namespace inkflow
