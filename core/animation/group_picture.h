// A picture of the stroke pattern groups over the painting: each group in its
// own colour (main stroke thick, transition strokes medium, decoration thin),
// circulating strokes white, ripple strokes cyan, with each stroke's flow path
// and an arrow at its downstream end, and every group's id in a label beside
// its main stroke (the ids `inkflow transfer --groups` takes).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/animation/pattern_groups.h"
#include "core/field/flow_grid.h"
#include "core/stroke.h"

namespace inkflow {

/// One group's label in the picture: its id and where the text box lies.
struct GroupLabel {
  int group = -1;  ///< index into PatternGroups::groups (the id in groups.json)
  cv::Rect box;    ///< picture pixels
};

/// Where render_group_picture puts each group's id: a box at its main
/// stroke's flow path (at its middle, or nudged along it or across it so no
/// two labels overlap when there is room), inside the picture. picture_size:
/// the picture's size; scale as below.
std::vector<GroupLabel> group_labels(const std::vector<SkeletalStroke>& strokes,
                                     const PatternGroups& groups, const cv::Size& picture_size,
                                     double scale);

/// painting: CV_8UC3 BGR (whole painting); returns the painting-sized picture
/// at scale (output pixels per painting pixel).
cv::Mat render_group_picture(const cv::Mat& painting, const std::vector<SkeletalStroke>& strokes,
                             const PatternGroups& groups, const FlowGrid& field,
                             double scale = 1.0);

}  // namespace inkflow
