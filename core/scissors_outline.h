// An object's outline from a few points clicked round it (TVCG 2016 Sec. 4.1:
// the user scribbles round an object; its outline follows the painting's
// edges), joined by Intelligent Scissors (Mortensen & Barrett, OpenCV's
// cv::segmentation::IntelligentScissorsMB).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/geometry.h"

namespace inkflow {

/// Joins points round an object (painting pixels, origin top-left, y down;
/// >= 3, in order round it) into a closed outline along the painting's
/// (CV_8UC3 BGR) edges, simplified by epsilon px (cv::approxPolyDP); the
/// outline's vertices are pixel centres. The scissors see a window round
/// the points (their bounds grown by 48 px, or a quarter of their larger
/// side): the outline stays inside it. Throws InputError naming `name`
/// for a point off the painting, points that enclose no area, or an outline
/// that crosses itself.
Polyline scissors_outline(const cv::Mat& painting, const Polyline& points, double epsilon,
                          const std::string& name);

}  // namespace inkflow
