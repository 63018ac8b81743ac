// Brush strokes painted into masks (issue 17: obstacle, freeze and water
// masks painted and erased by hand in the editor): a polyline swept by a disc.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// One stroke of a mask brush (not a painterly BrushStroke): the disc of radius pixels swept along
/// path (painting pixels, origin top-left, y down) paints the mask, or erases it.
struct MaskStroke {
  Polyline path;        ///< at least one point
  double radius = 8.0;  ///< pixels, > 0
  bool erase = false;   ///< clears the swept pixels instead of setting them
};

/// Applies the strokes to mask in order (CV_8UC1): painted pixels become
/// 255, erased ones 0. Each stroke covers every pixel (i, j) (its centre, in
/// painting pixels) within radius of its path (a single point is a disc).
void paint_brush(cv::Mat& mask, const std::vector<MaskStroke>& strokes);

}  // namespace inkflow
