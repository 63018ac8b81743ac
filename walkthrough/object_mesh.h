// The mesh of one scene object (TVCG 2016 Sec. 4.1): a constrained Delaunay
// triangulation of the object's outline with the painting's Canny edges
// inside it as constraints, refined (CGAL's Delaunay mesher) until no angle is
// below the quality bound and no edge longer than the size bound, so the
// mesh bends along the painted edges when heights lift it.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct ObjectMeshOptions {
  double canny_low = 60;  ///< Canny hysteresis thresholds (grey levels)
  double canny_high = 150;
  double edge_epsilon = 1.5;    ///< Ramer-Douglas-Peucker tolerance for edge polylines, px
  double min_edge_length = 12;  ///< shorter edge pieces are not constraints, px
  double clearance = 4;         ///< constraints keep this far from each other and the outline, px
  double max_edge = 24;         ///< size bound: longest triangle edge, px
  double min_angle_deg = 20.7;  ///< quality bound (CGAL's B = 0.125 is 20.7 degrees)
  int max_vertices = 40000;     ///< refinement stops here

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("canny_low", canny_low, {"grey", Range::between(0, 1000), "Canny hysteresis threshold, low"});
    v("canny_high", canny_high,
      {"grey", Range::between(0, 1000), "Canny hysteresis threshold, high"});
    v("edge_epsilon", edge_epsilon,
      {"px", Range::at_least(0), "Ramer-Douglas-Peucker tolerance for edge polylines"});
    v("min_edge_length", min_edge_length,
      {"px", Range::at_least(0), "shorter edge pieces are not constraints"});
    v("clearance", clearance,
      {"px", Range::at_least(0), "constraints keep this far from each other and the outline"});
    v("max_edge", max_edge, {"px", Range::above(0), "size bound: longest triangle edge"});
    v("min_angle_deg", min_angle_deg,
      {"deg", Range::between(0, 28), "quality bound (CGAL's B = 0.125 is 20.7 deg)"});
    v("max_vertices", max_vertices, {"", Range::between(3, 10000000), "refinement stops here"});
    v.rule(canny_high >= canny_low, "canny_high", "must be >= canny_low");
  }
};

struct ObjectMesh {
  std::vector<Vec2> vertices;  ///< painting pixels
  /// Vertex indices with positive signed area cross(b - a, c - a) in painting
  /// pixels (so clockwise as seen on screen, y down).
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<Vec2, 2>> constraints;  ///< the edge segments used (not the outline)
  Polyline outline;                              ///< the outline meshed (sharp corners chamfered)
  double min_angle_deg() const;                  ///< smallest triangle angle
};

/// The outline with every corner sharper than 60 degrees chamfered: the
/// corner is replaced by two points chamfer px along its edges, so the mesher
/// meets no input angle below 60 degrees (and then terminates with every
/// angle >= 20.7 degrees). outline: a simple polygon, painting pixels.
Polyline chamfer_sharp_corners(const Polyline& outline, double chamfer = 1.5);

/// Edge polylines of the painting (CV_8UC3 or CV_8UC1) inside the outline:
/// Canny, traced into chains, simplified (cv::approxPolyDP), split at turns
/// sharper than 60 degrees, and kept where they stay clearance px from the
/// outline and from each other; returned as segments.
std::vector<std::array<Vec2, 2>> edge_constraints(const cv::Mat& painting, const Polyline& outline,
                                                  const ObjectMeshOptions& options = {});

/// Meshes the outline (a simple polygon, painting pixels) with the painting's
/// edges inside it as constraints. Throws InputError naming `name` when the
/// outline has fewer than 3 points, no area or crosses itself.
ObjectMesh mesh_object(const cv::Mat& painting, const Polyline& outline,
                       const ObjectMeshOptions& options = {}, const std::string& name = "object");

}  // namespace inkflow
