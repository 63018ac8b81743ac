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
  int base_count = 0;         ///< regions below this are the mean-shift ones (after merges)
  std::vector<int> overlays;  ///< region base_count + j is the config's selector overlays[j]
  cv::Mat cleaned;            ///< the image's cleaned Sobel values (CV_32F), for clipping
};
PaintRegions paint_regions(const cv::Mat& image, const PaintConfig& config);

/// The same in two parts, for animation (regions re-grown or read every
/// frame): the base (mean-shift segments, merges, listed ids) of the first
/// frame, and the seeded and mask regions painted over it. settings:
/// base.count + one per overlay; overlays: the config's selector indices of
/// the seeded and mask regions, in order (region base.count + j is the j-th).
struct RegionPlan {
  RegionLabels base;
  std::vector<RegionPaint> settings;
  std::vector<int> overlays;
};
RegionPlan plan_regions(const cv::Mat& image, const PaintConfig& config);
/// The base labels with masks[j] (CV_8UC1, non-zero = in) painted as region
/// base.count + j, in order.
cv::Mat overlay_regions(const RegionPlan& plan, const std::vector<cv::Mat>& masks);
/// One seeded or mask region's mask (CV_8UC1, 255 in): grown from its seeds
/// over cleaned (CV_32F), or mask_image (when given; else its PNG), which
/// must have cleaned's size. Throws InputError naming the selector or mask.
cv::Mat overlay_mask(const RegionSelector& selector, const cv::Mat& cleaned,
                     const cv::Mat& mask_image = cv::Mat());

/// The config's seed pixels (given in the input image's pixels) moved to an
/// image scaled from `from` to `to` (--size).
void scale_seed_pixels(PaintConfig& config, cv::Size from, cv::Size to);

/// mask (CV_8UC1) at size: as it is, or scaled (nearest) when it has the
/// image's shape at another size (the image was scaled). Throws InputError
/// naming name for another shape.
cv::Mat fit_mask(const cv::Mat& mask, cv::Size size, const std::string& name);

/// The grid a region's field lives on: config cells over the mask's
/// bounding box grown by two cells (clipped to the image), or over the
/// whole image.
struct FieldGrid {
  int nx = 0, ny = 0;
  Rect box;
};
FieldGrid region_grid(const cv::Mat& mask, double cell);
FieldGrid image_grid(cv::Size size, double cell);
/// Whether a region's field kind is a fluid (fluid, vortex, hybrid): it
/// steps once a frame in an animation.
bool is_fluid_kind(const std::string& field);
/// The region's RBF field, or where it has no border to follow (a sliver)
/// the image's gradient-normal field.
FlowGrid region_rbf_or_gradient(const cv::Mat& image, const cv::Mat& mask, const FieldGrid& grid,
                                const RegionPaint& settings);

/// One region's field on a grid of config cells over the region's box
/// (grown by a few cells). mask: CV_8UC1, the region.
FlowGrid region_field(const cv::Mat& image, const cv::Mat& mask, const RegionPaint& settings,
                      double cell, std::uint64_t seed);

/// Every region's strokes (place_strokes; regions with an empty field have
/// none), in a seeded drawing order. labels: CV_32S; fields and styles: per
/// region.
std::vector<BrushStroke> place_all_strokes(const cv::Mat& image, const cv::Mat& labels,
                                           const std::vector<FlowGrid>& fields,
                                           const cv::Mat& cleaned,
                                           const std::vector<StrokeStyle>& styles,
                                           std::uint64_t seed);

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
