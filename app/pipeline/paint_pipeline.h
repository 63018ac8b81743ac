// The job of `inkflow paint` (issue 15): an image and its paint config in,
// regions (mean shift, merges, grown and mask regions), one field per
// region, the strokes placed, clipped and coloured, and the painting drawn
// by the GL brush renderer (headless EGL, as `inkflow shot`).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/painterly/brush_strokes.h"
#include "core/painterly/paint_config.h"
#include "core/painterly/paint_regions.h"
#include "core/progress.h"

namespace inkflow::pipeline {

/// The regions the config asks for over image (CV_8UC3): mean-shift
/// segments with the merges applied, then each listed seed or mask region
/// painted over them with the next id. A listed id is a mean-shift id (as
/// `paint --init` draws it): after a merge it names the merged region. settings[k] holds region k's
/// settings (the config's default for regions not listed). Throws
/// InputError naming the config entry (an unknown id in a merge or a
/// region, a seed off the image, a mask of another size or empty).
struct PaintRegions {
  RegionLabels labels;
  std::vector<RegionPaint> settings;
  cv::Mat cleaned;  ///< the image's cleaned Sobel values (CV_32F), for clipping
};
PaintRegions paint_regions(const cv::Mat& image, const PaintConfig& config);

/// One region's field on a grid of config cells over the region's box
/// (grown by a few cells). mask: CV_8UC1, the region.
FlowGrid region_field(const cv::Mat& image, const cv::Mat& mask, const RegionPaint& settings,
                      double cell, std::uint64_t seed);

struct PaintResult {
  cv::Mat painting;  ///< CV_8UC3 of the output size
  PaintRegions regions;
  std::vector<FlowGrid> fields;      ///< per region
  std::vector<BrushStroke> strokes;  ///< in drawing order
  double coverage = 0;               ///< fraction of the image under strokes (alpha >= 1/2)
};

/// Paints image. seed (when given) overrides the config's; size (when
/// given) is the output size (the image scaled to it first, aspect kept by
/// the caller). measure_coverage: also render the coverage pass.
PaintResult paint_image(const cv::Mat& image, const PaintConfig& config,
                        std::optional<std::uint64_t> seed, ProgressSink& progress,
                        bool measure_coverage = false);

/// The regions' fields as one grid over the image (cells of cell px, each
/// taking the field of its region at its centre), for a LIC picture.
FlowGrid combined_field(const PaintResult& result, cv::Size image, double cell);

/// A starter config for image: its mean-shift regions (segmentation
/// defaults), every region painted with the defaults. Returns the config
/// as JSON and the regions (for the labelled picture).
struct StarterConfig {
  nlohmann::json config;
  RegionLabels labels;
};
StarterConfig starter_paint_config(const cv::Mat& image);

}  // namespace inkflow::pipeline
