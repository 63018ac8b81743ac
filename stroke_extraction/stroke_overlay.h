// Pictures of extraction results for people: an overlay PNG and an SVG.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/stroke.h"

namespace inkflow {

struct OverlayOptions {
  double scale = 1.0;  ///< output size relative to the painting
  bool draw_flow_paths = true;
  bool draw_connection_points = true;
};

/// Draws skeletons (one colour per stroke, thickness ~ width), flow paths (red
/// with control points), connection points, obstacle candidates (blue, hatched)
/// and region outlines over a faded copy of the CV_8UC3 painting.
cv::Mat render_stroke_overlay(const cv::Mat& painting, const StrokeSet& strokes,
                              const OverlayOptions& options = {});

/// SVG document of the same (painting pixel coordinates).
std::string render_stroke_svg(const StrokeSet& strokes);

}  // namespace inkflow
