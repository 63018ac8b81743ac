// Destined regions and valves (TVCG 2016 Sec. 5.4): each stroke pattern group
// moves inside its destined region, the bounding box of its strokes in the
// frame of the local flow, extended by O_forward along the flow and by
// O_perpendicular across it. The region's downstream face is its flow-out
// valve and its upstream face its flow-in valve; when a group's flow-out valve
// opens into the next region downstream, the two valves are paired and the
// group's strokes pass on into that region instead of being removed at the
// valve, so ink travels from one region to the next without a jump.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/animation/pattern_groups.h"
#include "core/field/flow_grid.h"
#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

struct DestinedRegionOptions {
  double o_forward = 120.0;       ///< O_forward: extension along the flow, both ends, px
  double o_perpendicular = 24.0;  ///< O_perpendicular: extension across the flow, both sides, px
  double valve_reach = 160.0;     ///< a flow-out valve pairs with a region entered within this, px

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("o_forward", o_forward,
      {"px", Range::at_least(0), "O_forward: extension along the flow, both ends (Sec. 5.4)"});
    v("o_perpendicular", o_perpendicular,
      {"px", Range::at_least(0), "O_perpendicular: extension across the flow, both sides"});
    v("valve_reach", valve_reach,
      {"px", Range::at_least(0), "a flow-out valve pairs with a region entered within this"});
  }
};

/// An oriented box: points origin + a * axis + b * perp(axis) with a in
/// [a0, a1] (along the flow, downstream = a1) and b in [b0, b1]. Painting pixels.
struct DestinedRegion {
  Vec2 origin;
  Vec2 axis{1, 0};  ///< unit, downstream
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
  int successor = -1;  ///< group whose flow-in valve this region's flow-out valve feeds (-1: none)
  bool contains(const Vec2& p) const;
  /// Centre of the flow-out (downstream) face.
  Vec2 flow_out() const;
  /// Centre of the flow-in (upstream) face.
  Vec2 flow_in() const;
};

/// One destined region per group (index = group index), with valves paired:
/// the main stroke's head is traced on along the field from the flow-out valve
/// (stopping at blocked cells: nx * ny of the field's grid, may be empty), and
/// the first other region it is in within valve_reach that runs the same way
/// and whose flow-in valve lies past the middle of this one becomes the
/// successor (regions side by side are not paired).
std::vector<DestinedRegion> destined_regions(const std::vector<SkeletalStroke>& strokes,
                                             const PatternGroups& groups, const FlowGrid& field,
                                             const std::vector<unsigned char>& blocked,
                                             const DestinedRegionOptions& options = {});

}  // namespace inkflow
