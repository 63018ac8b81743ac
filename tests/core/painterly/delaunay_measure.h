// The density tests' independent check: OpenCV's own Delaunay (Subdiv2D) of
// stroke centres plus the image corners, for the largest triangle and the
// closest pair of strokes (edges to a corner are not pairs).
#pragma once

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace inkflow::testing {

/// (largest triangle area px², closest stroke pair px) of pts in an image of size.
inline std::pair<double, double> delaunay_measure(const std::vector<Vec2>& pts,
                                                  const cv::Size& size) {
  cv::Subdiv2D sub(cv::Rect(-1, -1, size.width + 3, size.height + 3));
  for (const auto& p : pts)
    sub.insert(cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)));
  const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
  for (const auto& c : {cv::Point2f(0, 0), cv::Point2f(w, 0), cv::Point2f(0, h), cv::Point2f(w, h)})
    sub.insert(c);
  std::vector<cv::Vec6f> tris;
  sub.getTriangleList(tris);
  double largest = 0, closest = 1e9;
  const cv::Rect2f inside(-0.5f, -0.5f, w + 1.f, h + 1.f);
  auto corner = [&](const cv::Point2f& p) {
    return (p.x == 0 || p.x == w) && (p.y == 0 || p.y == h);
  };
  for (const auto& t : tris) {
    const cv::Point2f a(t[0], t[1]), b(t[2], t[3]), c(t[4], t[5]);
    if (!inside.contains(a) || !inside.contains(b) || !inside.contains(c))
      continue;  // Subdiv2D's outer frame
    largest = std::max(largest, 0.5 * std::abs((b - a).cross(c - a)));
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      if (!corner(p) && !corner(q))
        closest = std::min(closest, static_cast<double>(cv::norm(p - q)));
  }
  return {largest, closest};
}

}  // namespace inkflow::testing
