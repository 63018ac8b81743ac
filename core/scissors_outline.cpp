#include "core/scissors_outline.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include "core/error.h"
#include "core/regions.h"

namespace inkflow {

Polyline scissors_outline(const cv::Mat& painting, const Polyline& points, double epsilon,
                          const std::string& name) {
  if (points.size() < 3) throw InputError(name, "needs at least 3 points round the object");
  check_points_on_image(points, painting.cols, painting.rows, name);
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(painting);
  std::vector<cv::Point> path;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const cv::Point a(cvRound(points[k].x), cvRound(points[k].y));
    const cv::Point b(cvRound(points[(k + 1) % points.size()].x),
                      cvRound(points[(k + 1) % points.size()].y));
    tool.buildMap(a);
    std::vector<cv::Point> piece;
    tool.getContour(b, piece, true);  // from a (the source) to b
    if (!piece.empty() && piece.front() != a) std::reverse(piece.begin(), piece.end());
    // Each piece ends where the next begins.
    path.insert(path.end(), piece.begin(), piece.empty() ? piece.end() : piece.end() - 1);
  }
  // Pieces that leave a point and come back along the same pixels (points
  // placed off the edge) make spurs: the outline is the outer boundary of
  // what the path encloses.
  cv::Mat filled = cv::Mat::zeros(painting.size(), CV_8U);
  cv::drawContours(filled, std::vector<std::vector<cv::Point>>{path}, 0, cv::Scalar(255),
                   cv::FILLED);
  cv::morphologyEx(filled, filled, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(filled, outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (outer.empty())
    throw InputError(name, "the points enclose no area along the painting's edges");
  const auto largest = std::max_element(
      outer.begin(), outer.end(),
      [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*largest, simple, epsilon, true);
  Polyline outline;
  for (const auto& p : simple) outline.push_back({p.x + 0.5, p.y + 0.5});
  if (outline.size() < 3 || std::abs(polygon_area(outline)) < 1.0)
    throw InputError(name, "the points enclose no area along the painting's edges");
  if (polygon_self_intersects(outline))
    throw InputError(name,
                     "the outline Intelligent Scissors found crosses itself; add points round the "
                     "object");
  return outline;
}

}  // namespace inkflow
