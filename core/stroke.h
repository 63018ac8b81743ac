// The stroke model shared by every stage: two-level skeletal strokes (TVCG 2016
// Sec. 4.2) and the ink masses found beside them. Extraction produces it;
// field building and animation read it. Coordinates are painting pixels,
// origin top-left, y down.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bspline.h"
#include "core/geometry.h"

namespace inkflow {

/// The flesh of a skeletal stroke (Hsu et al.): a triangle mesh of the stroke's
/// outline. Each vertex carries its painting position, a texture coordinate into
/// the painting and its skeletal coordinates, so the mesh can be re-deformed
/// along a moved skeleton: position = skeleton(s) + t * normal(s).
struct StrokeFlesh {
  std::vector<Vec2> vertices;  ///< painting pixels
  std::vector<Vec2> uv;        ///< texture coordinates: (x / W, y / H), in [0, 1]
  /// (s, t): s = arc length along the skeleton from its first point (pixels),
  /// t = signed offset across it (pixels, positive along perp(tangent), i.e. to
  /// the right of the direction of travel on screen).
  std::vector<Vec2> skeletal;
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices
};

/// Oscillation of the skeleton path about the flow path.
struct StrokeOscillation {
  double frequency = 0.0;  ///< waves per pixel of flow-path length (half the zero crossings)
  double magnitude = 0.0;  ///< mean absolute peak offset from the flow path, pixels
  double waves = 0.0;      ///< number of waves along the stroke (frequency * length)
};

/// A two-level skeletal stroke.
struct SkeletalStroke {
  int id = 0;
  /// Medial-axis polyline from one end to the other (painting pixels).
  Polyline skeleton;
  /// Full stroke width at each skeleton point (pixels); same size as skeleton.
  std::vector<double> width;
  /// Ink density at each skeleton point, 0 = paper, 1 = black; same size as skeleton.
  std::vector<double> ink;
  /// Indices into skeleton of the connection points (Ramer–Douglas–Peucker), first and last
  /// included.
  std::vector<int> connection_points;
  /// Lower level: a cubic B-spline through the skeleton with knots at the connection points.
  BSpline skeleton_path;
  /// Upper level: a least-squares line (degree 1) for strokes shorter than
  /// T_stroke, else a 5-control-point cubic B-spline.
  BSpline flow_path;
  StrokeFlesh flesh;
  double length = 0.0;           ///< skeleton arc length, pixels
  double mean_width = 0.0;       ///< pixels
  double ink_density = 0.0;      ///< mean ink density along the skeleton, [0, 1]
  double dry_brush_ratio = 0.0;  ///< fraction of the flesh footprint left unpainted, [0, 1]
  StrokeOscillation oscillation;
  /// True when the stroke depicts water and moves (identify_water_strokes);
  /// other ink in the region (foliage, rock texture, outlines, figures) stays
  /// still. Strokes read without the flag are water.
  bool water = true;
  /// True when the stroke was traced inside a mesh of touching arcs (a
  /// fish-scale or net wave, StrokeTracingOptions::mesh_min_cycles): one arc
  /// of the net between two contacts, not a stroke that runs through them.
  bool net_arc = false;
};

/// A large ink mass (rock, bank, seal) found inside a flow region: not a
/// stroke, but a candidate obstacle for the flow field.
struct InkMass {
  int id = 0;
  Polyline outline;        ///< closed outline, painting pixels
  double area = 0.0;       ///< pixels^2
  double max_width = 0.0;  ///< largest inscribed-circle diameter, pixels
  Rect bounds;
};

/// Everything extraction found in one painting, plus how it was run.
struct StrokeSet {
  int image_width = 0;
  int image_height = 0;
  std::string painting;            ///< path of the painting, as given
  std::vector<Rect> regions;       ///< flow-region rectangles
  std::vector<Polyline> polygons;  ///< flow-region polygons
  std::vector<SkeletalStroke> strokes;
  std::vector<InkMass> obstacles;
  nlohmann::json params = nlohmann::json::object();  ///< options that produced it
};

}  // namespace inkflow
