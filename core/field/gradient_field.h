// The fields of painterly regions that are no fluid: Litwinowicz's (1997)
// strokes normal to the image's gradient, and a constant angle.
#pragma once

#include <opencv2/core.hpp>

#include "core/field/flow_grid.h"

namespace inkflow {

/// The direction normal to the smoothed colour gradient (Litwinowicz 1997),
/// as unit vectors on nx x ny cells over region. image: CV_8UC3 (or
/// CV_8UC1), painting pixels. The gradient is the structure tensor's
/// principal axis (the colour channels' Sobel gradients summed as tensors,
/// Gaussian sigma pixels), so opposite gradients agree and flat areas take
/// their neighbours' direction through the smoothing; where the image is
/// flat even then, the field is (1, 0).
FlowGrid gradient_normal_field(const cv::Mat& image, int nx, int ny, const Rect& region,
                               double sigma = 4.0);

/// Unit vectors at angle_deg (clockwise on screen from +x) on every cell.
FlowGrid constant_field(int nx, int ny, const Rect& region, double angle_deg = 45.0);

}  // namespace inkflow
