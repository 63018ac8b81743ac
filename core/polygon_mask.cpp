#include "core/polygon_mask.h"

#include <opencv2/imgproc.hpp>

namespace inkflow {

void fill_polygon(cv::Mat& image, const Polyline& polygon, double value, cv::Point offset) {
  if (polygon.size() < 3) return;
  std::vector<std::vector<cv::Point>> pts(1);
  pts[0].reserve(polygon.size());
  for (const Vec2& v : polygon) pts[0].push_back(cv::Point(cvRound(v.x), cvRound(v.y)) + offset);
  cv::fillPoly(image, pts, cv::Scalar::all(value));
}

cv::Mat polygon_mask(const Polyline& polygon, cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  fill_polygon(m, polygon);
  return m;
}

cv::Mat polygons_mask(const std::vector<Polyline>& polygons, cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  for (const Polyline& p : polygons) fill_polygon(m, p);
  return m;
}

}  // namespace inkflow
