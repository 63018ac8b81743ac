// Stroke density control for painterly animation (issue 16; the painterly
// animation papers): a Delaunay triangulation (CGAL) of every stroke centre
// plus the image's corners; a stroke is inserted at the circumcentre (pulled
// inside the image) of any triangle larger than A_max, and of any pair of
// strokes closer than d_min one is deleted (the younger, or the one drawn
// lower), until neither is left.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

struct DensityOptions {
  double max_area = 40.0;          ///< A_max: a triangle larger than this gets a stroke, px²
  double min_distance = 2.0;       ///< d_min: two strokes closer than this lose one, px
  std::string remove = "younger";  ///< younger: the one with the smaller age; lower: drawn earlier
  int max_rounds = 12;             ///< insertion passes at most

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("max_area", max_area, {"px^2", Range::above(0), "A_max: larger triangles get a stroke"});
    v("min_distance", min_distance,
      {"px", Range::at_least(0), "d_min: closer pairs lose a stroke"});
    v.choice("remove", remove, {"younger", "lower"},
             {"", {}, "which of a close pair goes: the younger or the one drawn lower"});
    v("max_rounds", max_rounds, {"", Range::between(1, 1000), "insertion passes at most"});
    v.rule(min_distance * min_distance < 0.77 * max_area, "min_distance",
           "must be below sqrt(0.77 max_area): a triangle's circumcentre then keeps its distance");
  }
};

struct DensityEdit {
  std::vector<int> removed;  ///< indices into the centres, ascending
  std::vector<Vec2> inserted;
  /// Per inserted stroke, the triangle it filled: three stroke indices
  /// (into the centres; -1 for an image corner or a stroke inserted in this
  /// edit), for colours taken as their mean.
  std::vector<std::array<int, 3>> from;
};

/// One frame's density edit. centres: stroke centres (painting pixels);
/// ages: one per centre (frames; the younger is the smaller); drawn in the
/// order of the centres (index 0 lowest). image: the image's size.
DensityEdit density_control(const std::vector<Vec2>& centres, const std::vector<double>& ages,
                            const cv::Size& image, const DensityOptions& options = {});

}  // namespace inkflow
