// Stroke pattern groups (TVCG 2016 Sec. 4.4): streaming strokes are grouped
// round main strokes by advecting them along the field into the main stroke's
// grouping region; within a group the longer strokes are transition strokes,
// the rest decoration strokes. Circulating (whirl) and ripple strokes are kept
// apart for their own animation (Sec. 5.6).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

struct PatternGroupOptions {
  double t_main =
      60.0;  ///< T_main: streaming strokes longer than this are main-stroke candidates, px
  double n_stroke =
      24.0;  ///< N_stroke: side of the square swept along a main stroke's flow path, px
  int max_advect_steps =
      12;  ///< how far (in snake steps) a candidate is advected to meet a main stroke
  double transition_fraction =
      0.5;  ///< group members at least this fraction of the main's length are transition strokes
  double distance_weight =
      1.0;  ///< weight of the distance (per main length) in the best-match cost

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("t_main", t_main,
      {"px", Range::above(0),
       "T_main: streaming strokes longer than this are main-stroke candidates (Sec. 4.4)"});
    v("n_stroke", n_stroke,
      {"px", Range::above(0),
       "N_stroke: side of the square swept along a main stroke's flow path"});
    v("max_advect_steps", max_advect_steps,
      {"", Range::between(0, 10000),
       "how far (snake steps) a candidate is advected to meet a main stroke"});
    v("transition_fraction", transition_fraction,
      {"", Range::between(0, 1),
       "members at least this fraction of the main's length are transition strokes"});
    v("distance_weight", distance_weight,
      {"", Range::at_least(0), "weight of the distance (per main length) in the best-match cost"});
  }
};

/// One stroke pattern group: a main stroke and the strokes that travel with it.
struct StrokeGroup {
  int main = -1;                     ///< stroke index (into the strokes vector)
  std::vector<int> transition;       ///< longer members
  std::vector<int> decoration;       ///< shorter members
  std::vector<int> members() const;  ///< main, transition, decoration
};

/// Strokes of one circulating region: whirl strokes, or ripple strokes sorted
/// by distance from the centre (innermost first).
struct CirculatingGroup {
  int region = -1;  ///< index into the regions
  bool ripples = false;
  std::vector<int> strokes;
};

struct PatternGroups {
  std::vector<StrokeGroup> groups;
  std::vector<CirculatingGroup> circulating;
  /// group index per stroke (-1 for circulating strokes).
  std::vector<int> group_of;
  nlohmann::json to_json() const;
};

/// Groups the strokes. field: the flow field (painting pixels per frame);
/// regions: circulating regions with their stroke ids (from the field builder).
/// Stroke indices in the result index strokes.
PatternGroups group_strokes(const std::vector<SkeletalStroke>& strokes, const FlowGrid& field,
                            const std::vector<CirculatingRegion>& regions,
                            const PatternGroupOptions& options = {});

/// Non-rigid registration error of a stroke's flow path against a main
/// stroke's: the stroke is slid along the main flow path to the section of its
/// own length that it fits best after a rigid alignment (Procrustes), and the
/// mean distance there is returned (painting pixels).
double registration_error(const Polyline& stroke, const Polyline& main);

}  // namespace inkflow
