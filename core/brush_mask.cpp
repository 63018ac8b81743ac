#include "core/brush_mask.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

void paint_brush(cv::Mat& mask, const std::vector<MaskStroke>& strokes) {
  INKFLOW_CHECK(mask.type() == CV_8UC1);
  for (const MaskStroke& s : strokes) {
    INKFLOW_CHECK(s.radius > 0 && !s.path.empty());
    const uchar value = s.erase ? 0 : 255;
    // The swept disc's bounding box, clipped to the mask: only its pixels
    // are tested against the distance to the path.
    double x0 = s.path[0].x, x1 = x0, y0 = s.path[0].y, y1 = y0;
    for (const Vec2& p : s.path) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    const int i0 = std::max(0, static_cast<int>(std::floor(x0 - s.radius)));
    const int i1 = std::min(mask.cols - 1, static_cast<int>(std::ceil(x1 + s.radius)));
    const int j0 = std::max(0, static_cast<int>(std::floor(y0 - s.radius)));
    const int j1 = std::min(mask.rows - 1, static_cast<int>(std::ceil(y1 + s.radius)));
    if (i0 > i1 || j0 > j1) continue;
    const double r2 = s.radius * s.radius;
    for (int j = j0; j <= j1; ++j) {
      uchar* row = mask.ptr<uchar>(j);
      for (int i = i0; i <= i1; ++i) {
        const Vec2 q{static_cast<double>(i), static_cast<double>(j)};
        double best = dot(q - s.path[0], q - s.path[0]);
        for (std::size_t k = 0; k + 1 < s.path.size() && best > r2; ++k) {
          const Vec2 a = s.path[k], d = s.path[k + 1] - a;
          const double l2 = dot(d, d);
          const double t = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
          const Vec2 e = q - (a + d * t);
          best = std::min(best, dot(e, e));
        }
        if (best <= r2) row[i] = value;
      }
    }
  }
}

}  // namespace inkflow
