// Fitting the paper's two-level skeletal stroke to a refined medial axis
// (TVCG 2016 Sec. 4.2): connection points, skeleton path, flow path, flesh
// mesh with skeletal coordinates, and the stroke's properties.
#pragma once

#include <vector>

#include "core/options_schema.h"
#include "core/skeletal_deform.h"  // deform_flesh
#include "core/stroke.h"

namespace inkflow {

struct SkeletalStrokeOptions {
  double t_stroke = 60.0;    ///< T_stroke: shorter strokes get a straight flow path, pixels
  double rdp_epsilon = 1.0;  ///< Ramer–Douglas–Peucker tolerance for connection points, pixels
  int flow_control_points = 5;  ///< control points of a long stroke's cubic flow path
  double oscillation_deadband =
      0.3;  ///< offsets smaller than this do not count as crossings, pixels

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("t_stroke", t_stroke,
      {"px", Range::above(0), "T_stroke: shorter strokes get a straight flow path (Sec. 4.2)"});
    v("rdp_epsilon", rdp_epsilon,
      {"px", Range::above(0), "Ramer-Douglas-Peucker tolerance for connection points"});
    v("flow_control_points", flow_control_points,
      {"", Range::between(4, 64), "control points of a long stroke's cubic flow path"});
    v("oscillation_deadband", oscillation_deadband,
      {"px", Range::at_least(0), "offsets smaller than this do not count as crossings"});
  }
};

/// Builds a skeletal stroke. skeleton: >= 2 points ordered end to end (painting
/// pixels); width and ink: one value per point. image_width/height give the uv
/// frame: uv = ((x + 0.5) / W, (y + 0.5) / H). dry_brush_ratio is copied in.
SkeletalStroke fit_skeletal_stroke(const Polyline& skeleton, const std::vector<double>& width,
                                   const std::vector<double>& ink, double dry_brush_ratio,
                                   int image_width, int image_height,
                                   const SkeletalStrokeOptions& options = {});

/// Signed offsets of points from a curve (positive along perp(tangent)), pixels.
std::vector<double> signed_offsets(const Polyline& points, const Polyline& curve);

/// Oscillation of points about a curve: zero crossings (with a dead band) and peaks.
StrokeOscillation measure_oscillation(const Polyline& points, const Polyline& curve,
                                      double deadband);

}  // namespace inkflow
