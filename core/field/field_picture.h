// A picture of a flow field people can read: line-integral convolution (LIC,
// Cabral & Leedom) of white noise along the field over the painting, coloured
// by speed, with direction arrows, obstacles shaded and singular points
// marked by type.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/flow_grid.h"

namespace inkflow {

struct FieldPictureOptions {
  double scale = 1.0;             ///< output pixels per painting pixel
  int lic_length = 14;            ///< streamline half-length, output pixels
  int arrow_spacing = 48;         ///< output pixels between direction arrows (0 = none)
  double painting_weight = 0.35;  ///< how much of the painting shows through
};

/// painting: CV_8UC3 BGR, the whole painting (the field's region is cut out of
/// it) or empty for a white background; solid: nx * ny cell mask (may be
/// empty). Returns a CV_8UC3 BGR image of the region at options.scale.
/// Markers: centre = ring, focus = ring with dot, node = square, saddle = X;
/// circulating regions = thin circles.
cv::Mat render_field_picture(const cv::Mat& painting, const FlowGrid& field,
                             const std::vector<unsigned char>& solid,
                             const std::vector<Singularity>& singularities,
                             const std::vector<CirculatingRegion>& regions,
                             const FieldPictureOptions& options = {});

}  // namespace inkflow
