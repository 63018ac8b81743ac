// Polygons to pixel masks: the one polygon fill every stage uses (regions,
// obstacles, water, scene objects' outlines).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// Fills the inside of polygon (painting pixels, origin top-left, y down;
/// closed implicitly) into image with value: each vertex is rounded to the
/// nearest pixel and shifted by offset (pixels), then cv::fillPoly fills it
/// (the boundary pixels included). A polygon of fewer than 3 points has no
/// inside and fills nothing. image: any single- or multi-channel cv::Mat
/// (value is written to every channel).
void fill_polygon(cv::Mat& image, const Polyline& polygon, double value = 255,
                  cv::Point offset = {0, 0});

/// The polygon's inside as a CV_8UC1 mask of size: 255 inside, 0 elsewhere.
cv::Mat polygon_mask(const Polyline& polygon, cv::Size size);

/// The union of the polygons' insides as a CV_8UC1 mask of size.
cv::Mat polygons_mask(const std::vector<Polyline>& polygons, cv::Size size);

}  // namespace inkflow
