// The flow regions a user gives (rectangles and polygons, painting pixels):
// checking them against the painting and turning them into a mask.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// The flow regions: rectangles and polygons (painting pixels, origin
/// top-left, y down). An empty region list means the whole image.
struct FlowRegions {
  std::vector<Rect> rects;
  std::vector<Polyline> polygons;
};

/// Throws InputError when a region is empty, leaves the W x H image, or a
/// polygon has < 3 points, no area or crosses itself. rects_name and
/// polygons_name name the inputs in messages (the parameter or project key,
/// e.g. "project.json: regions"; the command line passes its flags).
void validate_regions(const FlowRegions& regions, int width, int height,
                      const std::string& rects_name = "regions",
                      const std::string& polygons_name = "polygons");

/// Throws InputError(name, "point (x, y) lies off the WxH painting") unless
/// every point lies inside the W x H image (0 <= x < W, 0 <= y < H).
void check_points_on_image(const Polyline& points, int width, int height, const std::string& name);

/// CV_8UC1 W x H mask, 255 inside any region (all 255 when there is none).
cv::Mat region_mask(const FlowRegions& regions, int width, int height);

}  // namespace inkflow
