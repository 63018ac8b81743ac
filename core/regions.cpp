#include "core/regions.h"

#include <cmath>

#include "core/error.h"
#include "core/polygon_mask.h"

namespace inkflow {

void validate_regions(const FlowRegions& regions, int W, int H, const std::string& rects_name,
                      const std::string& polygons_name) {
  for (const auto& r : regions.rects) {
    const std::string txt = rects_name + " " + std::to_string(r.x) + "," + std::to_string(r.y) +
                            "," + std::to_string(r.width) + "," + std::to_string(r.height);
    if (r.empty()) throw InputError(txt, "region is empty (width and height must be positive)");
    if (!r.inside_image(W, H))
      throw InputError(
          txt, "region lies outside the " + std::to_string(W) + "x" + std::to_string(H) + " image");
  }
  for (std::size_t i = 0; i < regions.polygons.size(); ++i) {
    const auto& p = regions.polygons[i];
    const std::string name = polygons_name + " polygon " + std::to_string(i);
    if (p.size() < 3)
      throw InputError(name, "needs at least 3 points, got " + std::to_string(p.size()));
    for (const auto& v : p)
      if (v.x < 0 || v.y < 0 || v.x > W || v.y > H)
        throw InputError(name, "point (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
                                   ") lies outside the " + std::to_string(W) + "x" +
                                   std::to_string(H) + " image");
    if (polygon_self_intersects(p)) throw InputError(name, "crosses itself");
    if (std::abs(polygon_area(p)) < 1.0) throw InputError(name, "has no area");
  }
}

void check_points_on_image(const Polyline& points, int W, int H, const std::string& name) {
  for (const Vec2& p : points)
    if (!(p.x >= 0 && p.y >= 0 && p.x < W && p.y < H))
      throw InputError(name, "point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                 ") lies off the " + std::to_string(W) + "x" + std::to_string(H) +
                                 " painting");
}

cv::Mat region_mask(const FlowRegions& regions, int W, int H) {
  if (regions.rects.empty() && regions.polygons.empty())
    return cv::Mat(H, W, CV_8U, cv::Scalar(255));
  cv::Mat m = cv::Mat::zeros(H, W, CV_8U);
  for (const auto& r : regions.rects) m(cv::Rect(r.x, r.y, r.width, r.height)).setTo(255);
  for (const auto& p : regions.polygons) fill_polygon(m, p);
  return m;
}

}  // namespace inkflow
