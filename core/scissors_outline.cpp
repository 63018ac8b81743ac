#include "core/scissors_outline.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include "core/error.h"
#include "core/regions.h"
#include "core/stage_cache.h"

namespace inkflow {

namespace {
/// Pixels round the points' bounds the scissors may use (at least; a
/// quarter of the bounds' larger side for big objects).
constexpr double kScissorsMargin = 48.0;
}  // namespace

Polyline scissors_outline(const cv::Mat& painting, const Polyline& points, double epsilon,
                          const std::string& name) {
  if (points.size() < 3) throw InputError(name, "needs at least 3 points round the object");
  check_points_on_image(points, painting.cols, painting.rows, name);
  // Cached by the painting's pixels, the points and epsilon (the outline
  // is checked again below either way).
  CacheKey key("scissors-v1");  // bump the version when the outline changes
  key.add(painting).add(epsilon);
  for (const Vec2& p : points) key.add(p.x).add(p.y);
  if (auto j = stage_cache().get_json(key); j && j->is_array() && j->size() >= 3) {
    Polyline cached;
    bool ok = true;
    for (const auto& v : *j) {
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
        ok = false;
        break;
      }
      cached.push_back({v[0].get<double>(), v[1].get<double>()});
    }
    if (ok && std::abs(polygon_area(cached)) >= 1.0 && !polygon_self_intersects(cached))
      return cached;
  }
  // The scissors work in a window round the points: the outline follows
  // the edges near them, and the features and shortest-path maps of the
  // whole painting would cost seconds a point on a museum scan.
  double x0 = points[0].x, y0 = points[0].y, x1 = x0, y1 = y0;
  for (const Vec2& p : points)
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double margin = std::max(kScissorsMargin, 0.25 * std::max(x1 - x0, y1 - y0));
  const cv::Rect window =
      cv::Rect(cvFloor(x0 - margin), cvFloor(y0 - margin), cvCeil(x1 - x0 + 2 * margin) + 1,
               cvCeil(y1 - y0 + 2 * margin) + 1) &
      cv::Rect(0, 0, painting.cols, painting.rows);
  const cv::Point offset = window.tl();
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(painting(window));
  std::vector<cv::Point> path;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const cv::Point a = cv::Point(cvRound(points[k].x), cvRound(points[k].y)) - offset;
    const cv::Point b = cv::Point(cvRound(points[(k + 1) % points.size()].x),
                                  cvRound(points[(k + 1) % points.size()].y)) -
                        offset;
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
  if (path.size() < 3)  // coincident points: nothing to enclose
    throw InputError(name, "the points enclose no area along the painting's edges");
  cv::Mat filled = cv::Mat::zeros(window.size(), CV_8U);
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
  for (const auto& p : simple) outline.push_back({p.x + offset.x + 0.5, p.y + offset.y + 0.5});
  if (outline.size() < 3 || std::abs(polygon_area(outline)) < 1.0)
    throw InputError(name, "the points enclose no area along the painting's edges");
  if (polygon_self_intersects(outline))
    throw InputError(name,
                     "the outline Intelligent Scissors found crosses itself; add points round the "
                     "object");
  nlohmann::json j = nlohmann::json::array();
  for (const Vec2& p : outline) j.push_back({p.x, p.y});
  stage_cache().put_json(key, j);
  return outline;
}

}  // namespace inkflow
