// A picture of the stroke pattern groups over the painting: each group in its
// own colour (main stroke thick, transition strokes medium, decoration thin),
// circulating strokes white, ripple strokes cyan, with each stroke's flow path
// and an arrow at its downstream end.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/animation/pattern_groups.h"
#include "core/field/flow_grid.h"
#include "core/stroke.h"

namespace inkflow {

/// painting: CV_8UC3 BGR (whole painting); returns the painting-sized picture
/// at scale (output pixels per painting pixel).
cv::Mat render_group_picture(const cv::Mat& painting, const std::vector<SkeletalStroke>& strokes,
                             const PatternGroups& groups, const FlowGrid& field,
                             double scale = 1.0);

}  // namespace inkflow
