// Stroke extraction: from a scanned painting and its flow regions to two-level
// skeletal strokes and ink-mass obstacle candidates (TVCG 2016 Sec. 4.2).
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/progress.h"
#include "core/regions.h"
#include "core/stroke.h"
#include "stroke_extraction/ink_density.h"
#include "stroke_extraction/ink_masses.h"
#include "stroke_extraction/ink_segmentation.h"
#include "stroke_extraction/skeletal_stroke_fit.h"
#include "stroke_extraction/skeleton_graph.h"
#include "stroke_extraction/stroke_profile.h"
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
  WashStrokeOptions wash;
  SkeletalStrokeOptions fit;
  WaterStrokeOptions water;        ///< telling water strokes from the rest (identify_water_strokes)
  double min_stroke_length = 8.0;  ///< shorter traces are dropped, pixels
  double min_aspect = 1.5;         ///< traces shorter than min_aspect * mean width are specks

  nlohmann::json to_json() const;
  /// Options from JSON of to_json()'s shape (keys present replace the
  /// defaults of *this); keys and types must already be checked against
  /// to_json() (check_against_schema). Nonsense values throw InputError
  /// naming source.
  ExtractOptions with_json(const nlohmann::json& j, const std::string& source) const;
};

/// Extracts the strokes of the water in a CV_8UC3 BGR painting.
/// Result coordinates are painting pixels (origin top-left, y down).
StrokeSet extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                          const ExtractOptions& options = {}, ProgressSink* progress = nullptr);

}  // namespace inkflow
