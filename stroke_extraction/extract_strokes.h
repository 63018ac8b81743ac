// Stroke extraction: from a scanned painting and its flow regions to two-level
// skeletal strokes and ink-mass obstacle candidates (TVCG 2016 Sec. 4.2).
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/progress.h"
#include "core/regions.h"
#include "core/stroke.h"
#include "stroke_extraction/ink_density.h"
#include "stroke_extraction/ink_masses.h"
#include "stroke_extraction/ink_segmentation.h"
#include "stroke_extraction/skeletal_stroke_fit.h"
#include "stroke_extraction/skeleton_graph.h"
#include "stroke_extraction/stroke_profile.h"
#include "stroke_extraction/stroke_splitting.h"
#include "stroke_extraction/stroke_tracing.h"
#include "stroke_extraction/wash_stroke.h"
#include "stroke_extraction/water_strokes.h"

namespace inkflow {

/// Every parameter of extraction, with its default. Written into strokes.json.
struct ExtractOptions {
  InkDensityOptions density;
  InkSegmentationOptions segmentation;
  InkMassOptions masses;
  SkeletonGraphOptions graph;
  StrokeTracingOptions tracing;
  StrokeProfileOptions profile;
  StrokeSplitOptions split;  ///< cutting traces where another stroke begins
  WashStrokeOptions wash;
  SkeletalStrokeOptions fit;
  WaterStrokeOptions water;        ///< telling water strokes from the rest (identify_water_strokes)
  double min_stroke_length = 8.0;  ///< shorter traces are dropped, pixels
  double min_aspect = 1.5;         ///< traces shorter than min_aspect * mean width are specks
  /// The largest area analysed at once (the regions' bounding box plus its
  /// margin), in megapixels. Extraction holds about 90 bytes per analysed
  /// pixel (measured: 1.6 GB for 17 Mpx), so the default keeps a run with a
  /// 12000 x 9000 scan read in under 4 GB. Larger: refused, with the way round.
  double max_megapixels = 30;
  /// The scan's resolution against the one these lengths suit: the
  /// development scans, about 2400 px across a section of a hanging scroll,
  /// where ripple lines are 5-15 px wide. Every length in pixels of these
  /// options is multiplied by it and every area by its square when the
  /// extraction and the water identification run (effective()). On the
  /// labelled real set scanned at 1.5 times, 1.5 here gives Lan Ying's lake
  /// back most of its figures at 1 (README). The animation scales the water
  /// texture's lengths (animation.texture: its shore margin, reach and
  /// blurs) by it too: they are lengths on the same scan. 1 = as written.
  double scale = 1;

  /// These options with scale applied (scaled_lengths) and scale 1.
  ExtractOptions effective() const {
    ExtractOptions e = scaled_lengths(*this, scale);
    e.scale = 1;
    return e;
  }

  /// The options as JSON (options_to_json), as strokes.json's "params" records them.
  nlohmann::json to_json() const { return options_to_json(*this); }
  /// Options from JSON (options_from_json): keys present replace those of
  /// *this; unknown keys, wrong types and values out of range throw
  /// InputError naming source, the key (and its line, with a document).
  ExtractOptions with_json(const nlohmann::json& j, const OptionsSource& source) const {
    return options_from_json(j, source, *this);
  }

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("density", density, {"", {}, "ink density (Sec. 4.2)"});
    v("segmentation", segmentation, {"", {}, "ink segmentation by hysteresis"});
    v("masses", masses, {"", {}, "ink masses: obstacle candidates"});
    v("graph", graph, {"", {}, "skeleton graph"});
    v("tracing", tracing, {"", {}, "stroke tracing through junctions"});
    v("wash", wash, {"", {}, "broad wash strokes"});
    v("profile", profile, {"", {}, "stroke profiles: centre and width"});
    v("split", split, {"", {}, "cutting a trace where another stroke begins (tip to tip)"});
    v("fit", fit, {"", {}, "two-level skeletal strokes"});
    v("water", water, {"", {}, "telling the water's strokes from other ink (issue 11)"});
    v("min_stroke_length", min_stroke_length,
      {"px", Range::at_least(0), "shorter traces are dropped"});
    v("min_aspect", min_aspect,
      {"", Range::at_least(0), "traces shorter than this many mean widths are specks"});
    v("max_megapixels", max_megapixels,
      {"Mpx", Range::between(0.01, 10000),
       "largest area analysed at once (about 90 bytes a pixel); more is refused"});
    v("scale", scale,
      {"", Range::between(0.1, 20),
       "the scan's resolution against the one the lengths suit (about 2400 px across a scroll "
       "section): every length here and in animation.texture is multiplied by it, every area "
       "by its square"});
  }
};

/// The area extract_strokes analyses: the bounding box of the regions (the
/// whole painting when there are none) grown by the density block, clipped to
/// the painting. Painting pixels, origin top-left.
cv::Rect extraction_area(cv::Size painting, const FlowRegions& regions, const ExtractOptions& o);

/// Issue 18 (big scans): throws InputError naming source when
/// extraction_area is larger than o.max_megapixels, saying how large it is,
/// about how much memory it would take, and the ways round it (a region or
/// polygon round the water, a smaller scan, or a larger max_megapixels).
void check_extraction_size(cv::Size painting, const FlowRegions& regions, const ExtractOptions& o,
                           const std::string& source);

/// Extracts the strokes of the water in a CV_8UC3 BGR painting.
/// Result coordinates are painting pixels (origin top-left, y down).
StrokeSet extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                          const ExtractOptions& options = {}, ProgressSink* progress = nullptr);

}  // namespace inkflow
