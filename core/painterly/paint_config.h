// The paint config (`paint.json`, issue 15): how `inkflow paint` divides an
// image into regions and paints each with its own field and strokes. Every
// value is read through the options schema (core/options_schema.h): unknown
// keys, wrong types and bad values are errors naming the file, the line and
// the key, and the config in force is written beside every painting.
//
//   {"inkflow_paint": 1, "seed": 1, "canvas": [236, 232, 224], ...globals...,
//    "segmentation": {...}, "merge": [[0, 3], [5, 6, 7]],
//    "default": {...region settings...},
//    "regions": [{"id": 2, ...}, {"seed": [[x, y], ...], "g": 10, ...},
//                {"mask": "cypress.png", ...}]}
//
// Ids are the mean-shift regions' (as `paint --init` draws them; a merged
// set is named by any of its ids); seeded and mask regions are painted over
// them in the order listed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/field/hybrid_field.h"
#include "core/field/painterly_fluid.h"
#include "core/field/region_rbf_field.h"
#include "core/field/vortex_particles.h"
#include "core/options_schema.h"
#include "core/painterly/brush_strokes.h"
#include "core/painterly/cleaned_sobel.h"
#include "core/painterly/paint_regions.h"
#include "core/painterly/stroke_animation.h"

namespace inkflow {

/// One region's settings.
struct RegionPaint {
  /// fluid | vortex (fluid forced by vortex particles) | rbf | hybrid | gradient | constant.
  std::string field = "gradient";
  double angle_deg = 45.0;  ///< the constant field's angle (clockwise on screen from +x)
  PainterlyFluidOptions fluid;
  VortexOptions vortex;
  RegionRbfOptions rbf;
  HybridOptions hybrid;
  StrokeStyle strokes;
  /// Animation: a stroke is repainted when the SSD between its colour and
  /// the image's under it exceeds this (summed over channels, [0, 1] units;
  /// 0 = never; -1 = by the field: 0.12 for fluids, 0.01 for the rest).
  double recolour_ssd = -1;
  /// recolour_ssd in force.
  double recolour_threshold() const {
    if (recolour_ssd >= 0) return recolour_ssd;
    return field == "fluid" || field == "vortex" || field == "hybrid" ? 0.12 : 0.01;
  }

  template <class V>
  void visit(V& v) {
    v.choice("field", field, {"fluid", "vortex", "rbf", "hybrid", "gradient", "constant"},
             {"", {}, "the region's field kind"});
    v("angle_deg", angle_deg, {"deg", Range::between(-360, 360), "the constant field's angle"});
    v("fluid", fluid, {"", {}, "the fluid (fluid, vortex, hybrid)"});
    v("vortex", vortex, {"", {}, "vortex particles (vortex)"});
    v("rbf", rbf, {"", {}, "the RBF field's control points (rbf, hybrid)"});
    v("hybrid", hybrid, {"", {}, "the hybrid blend (hybrid)"});
    v("strokes", strokes, {"", {}, "the region's strokes"});
    v("recolour_ssd", recolour_ssd,
      {"", Range::between(-1, 3),
       "animation: repaint a stroke when its colour SSD exceeds this (-1: 0.12 for fluids, "
       "0.01 else)"});
  }
};

/// Everything but the regions list (those are read by read_paint_config).
struct PaintGlobals {
  std::uint64_t seed = 1;  ///< every random choice (overridden by --seed)
  int canvas_r = 236, canvas_g = 232, canvas_b = 224;  ///< the canvas colour under the strokes
  bool source_behind = false;                          ///< draw the source image under the strokes
  double cell = 4.0;                                   ///< field grid cell, px
  int brushes = 6;                                     ///< procedural bristle brushes made
  CleanedSobelOptions edges;
  MeanShiftOptions segmentation;
  StrokeAnimationOptions animation;  ///< how `paint` animates (video, or --frames N)

  template <class V>
  void visit(V& v) {
    v("seed", seed, {"", {}, "every random choice"});
    v("canvas_r", canvas_r, {"", Range::between(0, 255), "canvas colour, red"});
    v("canvas_g", canvas_g, {"", Range::between(0, 255), "canvas colour, green"});
    v("canvas_b", canvas_b, {"", Range::between(0, 255), "canvas colour, blue"});
    v("source_behind", source_behind, {"", {}, "draw the source image under the strokes"});
    v("cell", cell, {"px", Range::between(1, 256), "field grid cell"});
    v("brushes", brushes, {"", Range::between(1, 64), "procedural bristle brushes made"});
    v("edges", edges, {"", {}, "the cleaned Sobel values (clipping, region growing)"});
    v("segmentation", segmentation, {"", {}, "mean-shift regions"});
    v("animation", animation, {"", {}, "animation: stroke motion, fades, density control"});
  }
};

/// How a listed region is chosen.
/// A listed region's entry may hold "particles": [[x, y, strength], ...],
/// vortex particles placed by hand (painting pixels, Γ in px²/frame, > 0
/// clockwise on screen); they become its vortex.particles.
struct RegionSelector {
  std::vector<int> ids;          ///< mean-shift ids (after merges), or
  std::vector<cv::Point> seeds;  ///< seed pixels of a grown region (with g), or
  double g = 10.0;               ///< growth bound on the cleaned Sobel values
  std::string mask;              ///< a mask PNG (resolved path; non-zero = the region)
  std::string where;             ///< "paint.json: line 12: regions/3", for messages
};

struct PaintConfig {
  PaintGlobals globals;
  std::vector<std::vector<int>> merge;  ///< sets of mean-shift ids joined into one
  RegionPaint defaults;                 ///< regions not listed (and the base of listed ones)
  std::vector<RegionSelector> selectors;
  std::vector<RegionPaint> settings;  ///< one per selector
  std::string file;                   ///< where it was read from ("" = made in code)

  /// The config as JSON (every value, the regions' resolved mask paths).
  nlohmann::json to_json() const;
};

/// Reads a paint config. Throws InputError naming the file, the line and
/// the key for an unknown key, a wrong type or a bad value; mask paths are
/// resolved against the file's folder.
PaintConfig read_paint_config(const std::string& path);

/// The same from JSON made in code (the editor's edits): messages name path
/// and the key (no lines); mask paths resolve against path's folder.
PaintConfig paint_config_from_json(const nlohmann::json& config, const std::string& path);

}  // namespace inkflow
