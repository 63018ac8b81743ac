// Whirls from painted arcs (TVCG 2016 Sec. 4.4): strokes whose skeletons are
// circular arcs (the painter's Chiu-je strokes) and the circulating regions
// their clusters round a common centre make.
#pragma once

#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"
#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

/// A stroke whose flow path is a circular arc round a centre (a Chiu-je stroke).
struct ArcStroke {
  int stroke = 0;       ///< stroke id
  Vec2 centre;          ///< fitted circle centre, painting pixels
  double radius = 0;    ///< pixels
  double span_deg = 0;  ///< angle the stroke covers round the centre
  double width = 0;     ///< the stroke's mean width, pixels
};

struct ArcOptions {
  double min_span_deg = 60.0;  ///< arcs must turn at least this far round their centre
  double max_residual = 0.12;  ///< RMS distance from the circle / radius
  double max_radius = 0.3;     ///< fraction of the region's smaller side
  /// Arcs tighter than this many pixels, or than min_radius_widths of their
  /// own mean width, are hooks and curls (a dot's tail, a grass blade's
  /// turn), not the rings round a whirl's eye.
  double min_radius = 8.0;
  double min_radius_widths = 2.0;
  /// Arcs whose centres lie within cluster * radius join: the rings of one
  /// whirl share its eye (0.6 and 0.4 let a marsh's curved bank lines, centres
  /// up to 0.33 r apart, make one).
  double cluster = 0.3;
  /// Rings a whirl needs (a lone curl is no whirl, however far it turns).
  /// Its arcs are rings of their own when their radii differ by at least
  /// half their widths' sum (two rings side by side at one radius would be
  /// one band of ink): the two halves of one cap drawn in two strokes (a
  /// distant peak's or a bird's caret, radii 12.6 and 11.5 px, 6.0 and
  /// 2.7 px wide) are one ring.
  int min_arcs = 2;
  double region_scale = 2.0;  ///< region radius = this * the largest arc radius

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("min_span_deg", min_span_deg,
      {"deg", Range::between(0, 360), "arcs must turn at least this far round their centre"});
    v("max_residual", max_residual,
      {"", Range::at_least(0), "RMS distance from the circle / radius"});
    v("max_radius", max_radius,
      {"", Range::above(0), "largest arc radius, fraction of the region's smaller side"});
    v("min_radius", min_radius,
      {"px", Range::at_least(0),
       "arcs tighter than this are hooks and curls, not a whirl's rings"});
    v("min_radius_widths", min_radius_widths,
      {"", Range::at_least(0), "... or tighter than this many of their own mean widths"});
    v("cluster", cluster,
      {"", Range::at_least(0), "arcs whose centres lie within cluster * radius join"});
    v("min_arcs", min_arcs,
      {"", Range::at_least(1),
       "rings a whirl needs (arcs whose radii differ by at least half their widths' sum)"});
    v("region_scale", region_scale,
      {"", Range::above(0), "whirl region radius = this * the largest arc radius"});
  }
};

/// The strokes whose skeletons are circular arcs (least-squares circle fit).
std::vector<ArcStroke> find_arc_strokes(const std::vector<SkeletalStroke>& strokes,
                                        const Rect& region, const ArcOptions& options = {});

/// Circulating regions from clusters of arc strokes round a common centre (the
/// painter's Chiu-je strokes round a whirl, Sec. 4.4), merged with the regions
/// already found (a region whose centre lies in another is dropped). Spin as
/// for find_circulating_regions.
/// A cluster whose centre lies on an obstacle (strokes bending round a rock),
/// whose arcs cover less than a half turn in total or lie on fewer than
/// min_arcs rings (ArcOptions::min_arcs) is not a whirl.
/// solid: the stream grid's obstacle cells (may be empty).
std::vector<CirculatingRegion> regions_from_arcs(const std::vector<ArcStroke>& arcs,
                                                 std::vector<CirculatingRegion> existing,
                                                 const FlowGrid& stream,
                                                 const std::vector<unsigned char>& solid,
                                                 const std::vector<Vec2>& obstacle_centres,
                                                 const Vec2& direction,
                                                 const ArcOptions& options = {});

}  // namespace inkflow
