#include "core/field/hybrid_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

FlowGrid hybrid_field(const FlowGrid& t, const FlowGrid& v, const cv::Mat& dist,
                      const HybridOptions& o) {
  INKFLOW_CHECK(t.nx == v.nx && t.ny == v.ny && dist.type() == CV_32FC1 && o.width > 0);
  double vs = 0, ts = 0;
  int n = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double a = std::hypot(v.u[k], v.v[k]), b = std::hypot(t.u[k], t.v[k]);
    if (a > 0) vs += a, ts += b, ++n;
  }
  const double scale = n > 0 && ts > 1e-12 ? vs / ts : 1.0;
  FlowGrid out(v.nx, v.ny, v.region);
  for (int j = 0; j < v.ny; ++j)
    for (int i = 0; i < v.nx; ++i) {
      const Vec2 c = v.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x), 0, dist.cols - 1);
      const int y = std::clamp(static_cast<int>(c.y), 0, dist.rows - 1);
      const double d = dist.at<float>(y, x);
      const Vec2 tv = scale * t.at(i, j), vv = v.at(i, j);
      Vec2 r;
      if (d < o.width)
        r = ((o.width - d) / o.width) * tv + (d / o.width) * vv;
      else if (norm(vv) < o.min_speed)
        r = tv;
      else
        r = vv;
      out.set(i, j, r);
    }
  return out;
}

}  // namespace inkflow
