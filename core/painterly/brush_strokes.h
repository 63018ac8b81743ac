// Painterly brush strokes (issue 15; Litwinowicz 1997 and the two painterly
// papers): stroke centres from a 2D Halton sequence (bases 2 and 3) at the
// region's spacing, offset by the seed; each stroke's colour is the image's
// at its centre plus its own constant deltas. Curved strokes trace their
// centre line forward and backward through the region's field in steps of
// half a cell (bilinear), straight ones run along the field's direction at
// the centre turned by their angle delta; both stop at their length, at the
// region's border and, when clipping, where the cleaned Sobel value falls
// after rising (they crossed an edge) or exceeds a threshold.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/random_stream.h"

namespace inkflow {

/// How one region's strokes look (the paint config's per-region values).
struct StrokeStyle {
  double spacing = 5.0;    ///< pixels between stroke centres (Halton density)
  double width_min = 4.0;  ///< stroke width drawn uniformly in [min, max], px
  double width_max = 7.0;
  double length_min = 12.0;  ///< stroke length drawn uniformly in [min, max], px
  double length_max = 32.0;
  double intensity_jitter = 0.08;  ///< constant intensity delta in ± this (of full scale)
  double colour_jitter = 0.04;     ///< constant per-channel colour delta in ± this
  double angle_jitter_deg = 8.0;   ///< constant angle delta in ± this (straight strokes)
  bool curved = true;              ///< trace the field (else straight along it)
  std::string clip = "edge";       ///< edge: stop where the edge value falls after rising;
                                   ///< threshold: where it exceeds clip_threshold; none
  double clip_threshold = 20.0;    ///< the threshold mode's limit
  int brush = 0;                   ///< the brush texture's index

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("spacing", spacing, {"px", Range::between(1, 1000), "pixels between stroke centres"});
    v("width_min", width_min, {"px", Range::between(0.5, 500), "narrowest stroke"});
    v("width_max", width_max, {"px", Range::between(0.5, 500), "widest stroke"});
    v("length_min", length_min, {"px", Range::between(0, 5000), "shortest stroke"});
    v("length_max", length_max, {"px", Range::between(0, 5000), "longest stroke"});
    v("intensity_jitter", intensity_jitter,
      {"", Range::between(0, 1), "constant intensity delta within +- this"});
    v("colour_jitter", colour_jitter,
      {"", Range::between(0, 1), "constant per-channel colour delta within +- this"});
    v("angle_jitter_deg", angle_jitter_deg,
      {"deg", Range::between(0, 180), "constant angle delta within +- this (straight strokes)"});
    v("curved", curved, {"", {}, "trace the field (else straight along it)"});
    v.choice("clip", clip, {"edge", "threshold", "none"},
             {"",
              {},
              "edge: stop where the edge value falls after rising; threshold: above "
              "clip_threshold; none"});
    v("clip_threshold", clip_threshold, {"", Range::at_least(0), "the threshold mode's limit"});
    v("brush", brush, {"", Range::between(0, 63), "the brush texture's index"});
  }
};

/// One stroke (the papers' stroke data).
struct BrushStroke {
  Vec2 centre;        ///< painting pixels
  double width = 0;   ///< px
  double length = 0;  ///< px asked for (the spine may be shorter: clipped)
  cv::Vec3f colour;   ///< BGR in [0, 1]: the image's at the centre plus the deltas
  double d_intensity = 0;
  cv::Vec3f d_colour;
  double d_angle = 0;  ///< degrees
  int region = 0;
  double age = 0;    ///< frames (animation)
  double alpha = 1;  ///< [0, 1]
  int brush = 0;
  Polyline spine;  ///< the centre line, painting pixels, from one end to the other
};

/// The first n points of the 2D Halton sequence (bases 2 and 3) in [0, 1)²,
/// shifted by offset modulo 1 (Cranley–Patterson rotation).
std::vector<Vec2> halton_points(int n, const Vec2& offset = {0, 0});

/// The image's colour (CV_8UC3) at p (painting pixels; bilinear between
/// pixel centres, clamped at the border), BGR in [0, 1].
cv::Vec3f image_colour(const cv::Mat& image, const Vec2& p);

/// A new stroke of region at centre: width, length and its constant deltas
/// drawn from style with rng (in that order); no colour and no spine yet.
BrushStroke draw_stroke(const Vec2& centre, int region, const StrokeStyle& style,
                        RandomStream& rng);

/// s.colour = base (BGR in [0, 1], the image's colour under the stroke) plus
/// the stroke's intensity and colour deltas, clamped to [0, 1].
void set_base_colour(BrushStroke& s, const cv::Vec3f& base);

/// A stroke's centre line through field from centre: forward and backward
/// in steps of half a cell until length / 2 each way or clipped. labels
/// (CV_32S) and region: the stroke stays in its region; cleaned: the cleaned
/// Sobel values (CV_32F) for clipping. straight: along the field's
/// direction at the centre turned by angle_deg, not tracing.
Polyline trace_spine(const Vec2& centre, double length, const FlowGrid& field,
                     const cv::Mat& labels, int region, const cv::Mat& cleaned,
                     const StrokeStyle& style, double angle_deg = 0);

/// The strokes of one region: centres from the Halton sequence over the
/// region's box (offset by seed), kept inside the region; widths, lengths
/// and deltas drawn from the style with the seed; colour from image
/// (CV_8UC3) at the centre; spines traced. field: the region's field.
std::vector<BrushStroke> place_strokes(const cv::Mat& image, const cv::Mat& labels, int region,
                                       const FlowGrid& field, const cv::Mat& cleaned,
                                       const StrokeStyle& style, std::uint64_t seed);

/// The stroke's outline as a triangle strip: for each spine point the
/// points ±width/2 along the spine's normal (left, right, left, right, ...).
std::vector<Vec2> stroke_strip(const BrushStroke& stroke);

/// The same for a spine and a width into out (cleared first; reused by
/// renderers drawing many strokes). centre: the dab's place when the spine
/// has fewer than 2 points.
void stroke_strip(const Polyline& spine, double width, const Vec2& centre, std::vector<Vec2>& out);

}  // namespace inkflow
