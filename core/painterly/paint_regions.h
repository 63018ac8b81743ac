// The regions of a painterly rendering (issue 15), each painted with its own
// field and strokes: mean-shift colour segments (cv::pyrMeanShiftFiltering,
// then connected pixels of one filtered colour, tiny segments merged into
// the neighbour nearest in colour), user merges of any set of
// them, and regions grown from user seed pixels until bounded by cleaned
// Sobel values above G. (Boolean mask PNGs, the third source, are read by
// the caller.)
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/options_schema.h"

namespace inkflow {

struct MeanShiftOptions {
  double spatial_radius = 8;  ///< pyrMeanShiftFiltering's sp, pixels of the working image
  double colour_radius = 24;  ///< its sr, colour units
  int work_width = 480;       ///< segment a copy at most this wide (labels scaled back)
  double colour_tolerance =
      3;                    ///< neighbours within this (per channel) of each other join a segment
  double min_area = 0.004;  ///< segments smaller than this fraction of the image are merged

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("spatial_radius", spatial_radius, {"px", Range::above(0), "mean-shift spatial radius"});
    v("colour_radius", colour_radius, {"", Range::above(0), "mean-shift colour radius"});
    v("work_width", work_width,
      {"px", Range::between(64, 100000), "segment a copy at most this wide"});
    v("colour_tolerance", colour_tolerance,
      {"", Range::at_least(0), "neighbours within this per channel join one segment"});
    v("min_area", min_area,
      {"", Range::between(0, 0.5), "segments smaller than this fraction of the image merge"});
  }
};

/// Region labels of image (CV_8UC3): CV_32S of its size, ids 0..count-1
/// (consecutive, numbered in raster order of their first pixel).
struct RegionLabels {
  cv::Mat labels;
  int count = 0;
};
RegionLabels mean_shift_regions(const cv::Mat& image, const MeanShiftOptions& options = {});

/// Each set of ids becomes one region; ids are renumbered consecutively in
/// raster order. Throws InputError(source, "no region N ...") for an id the
/// labels do not have.
RegionLabels merge_regions(const RegionLabels& labels, const std::vector<std::vector<int>>& sets,
                           const std::string& source);

/// The region grown from seeds (4-connected) over pixels whose cleaned
/// Sobel value (core/painterly/cleaned_sobel.h) is at most G. CV_8UC1, 255 =
/// the region. Throws InputError(source, ...) for a seed off the image.
cv::Mat grow_region(const cv::Mat& cleaned_sobel, const std::vector<cv::Point>& seeds, double g,
                    const std::string& source);

/// A picture of the labels: each region in a distinct colour over the
/// image, outlined, with its id written at its largest inscribed point.
cv::Mat region_picture(const cv::Mat& image, const RegionLabels& labels);

}  // namespace inkflow
