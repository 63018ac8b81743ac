#include "core/animation/background.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

cv::Mat stroke_mask(const std::vector<SkeletalStroke>& strokes, cv::Size size, int margin) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  for (const auto& s : strokes)
    for (const auto& t : s.flesh.triangles) {
      cv::Point p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = cv::Point(cvRound(s.flesh.vertices[t[k]].x), cvRound(s.flesh.vertices[t[k]].y));
      cv::fillConvexPoly(m, p, 3, cv::Scalar(255), cv::LINE_8);
    }
  if (margin > 0)
    cv::dilate(
        m, m,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1)));
  return m;
}

cv::Mat mesh_coverage(const std::vector<StrokeFlesh>& meshes, cv::Size size) {
  cv::Mat count(size, CV_8U, cv::Scalar(0));
  cv::Mat mine(size, CV_8U, cv::Scalar(0));  // this mesh's triangles per pixel
  for (const StrokeFlesh& f : meshes) {
    if (f.triangles.empty()) continue;
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    for (const Vec2& v : f.vertices)
      x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x),
      y1 = std::max(y1, v.y);
    const cv::Rect box =
        cv::Rect(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                 static_cast<int>(std::ceil(x1 - x0)) + 3,
                 static_cast<int>(std::ceil(y1 - y0)) + 3) &
        cv::Rect(0, 0, size.width, size.height);
    if (box.empty()) continue;
    for (const auto& t : f.triangles) {
      Vec2 a = f.vertices[t[0]], b = f.vertices[t[1]], c = f.vertices[t[2]];
      double area = cross(b - a, c - a);
      if (area == 0) continue;
      if (area < 0) std::swap(b, c), area = -area;
      const int tx0 =
          std::max(box.x, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}) - 0.5)));
      const int tx1 = std::min(box.x + box.width - 1,
                               static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}) - 0.5)));
      const int ty0 =
          std::max(box.y, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}) - 0.5)));
      const int ty1 = std::min(box.y + box.height - 1,
                               static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}) - 0.5)));
      for (int y = ty0; y <= ty1; ++y) {
        uchar* row = mine.ptr<uchar>(y);
        for (int x = tx0; x <= tx1; ++x) {
          const Vec2 p{x + 0.5, y + 0.5};
          if (cross(b - a, p - a) > 0 && cross(c - b, p - b) > 0 && cross(a - c, p - c) > 0)
            row[x] = static_cast<uchar>(std::min(255, row[x] + 1));
        }
      }
    }
    cv::Mat roi = count(box);
    cv::add(roi, mine(box), roi);
    mine(box).setTo(0);
  }
  return count;
}

}  // namespace inkflow
