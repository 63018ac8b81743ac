// The mask of the connected components a caller keeps (the pattern behind
// dropping slivers, islands, off-tint pieces and unsupported pieces of water).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace inkflow {

/// 255 where a pixel's label is kept, else 0. labels: CV_32S, as from
/// cv::connectedComponents (0 = background); keep: indexed by label, its
/// size above the largest label (keep[0] decides the background's pixels).
/// Returns CV_8UC1 of labels' size.
cv::Mat kept_components(const cv::Mat& labels, const std::vector<uchar>& keep);

}  // namespace inkflow
