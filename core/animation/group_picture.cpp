#include "core/animation/group_picture.h"

#include <opencv2/imgproc.hpp>

#include "core/animation/snake_advection.h"
#include "core/error.h"

namespace inkflow {

cv::Mat render_group_picture(const cv::Mat& painting, const std::vector<SkeletalStroke>& strokes,
                             const PatternGroups& groups, const FlowGrid& field, double scale) {
  INKFLOW_CHECK(scale > 0);
  cv::Mat out;
  cv::resize(painting, out, cv::Size(), scale, scale, cv::INTER_AREA);
  out = out * 0.55 + cv::Scalar(255, 255, 255) * 0.45;
  auto px = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * scale * 4)),
                     static_cast<int>(std::lround(p.y * scale * 4)));
  };
  auto draw = [&](int k, const cv::Scalar& colour, int thickness) {
    const Polyline path = orient_downstream(strokes[k].flow_path.sample(24), field);
    std::vector<cv::Point> pts;
    for (const auto& p : path) pts.push_back(px(p));
    cv::polylines(out, pts, false, colour, thickness, cv::LINE_AA, 2);
    if (pts.size() >= 2)
      cv::arrowedLine(out, pts[pts.size() - 2], pts.back(), colour, thickness, cv::LINE_AA, 2, 4.0);
  };
  for (std::size_t g = 0; g < groups.groups.size(); ++g) {
    // Distinct hues round the colour wheel.
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((g * 47) % 180, 220, 200)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    const cv::Scalar colour(c[0], c[1], c[2]);
    for (int k : groups.groups[g].decoration) draw(k, colour, 1);
    for (int k : groups.groups[g].transition) draw(k, colour, 2);
    draw(groups.groups[g].main, colour, 4);
  }
  for (const auto& c : groups.circulating)
    for (int k : c.strokes)
      draw(k, c.ripples ? cv::Scalar(230, 220, 40) : cv::Scalar(255, 255, 255), 3);
  return out;
}

}  // namespace inkflow
