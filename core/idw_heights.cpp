#include "core/idw_heights.h"

#include <cmath>

namespace inkflow {

std::vector<double> idw_heights(const std::vector<Vec2>& points, const Polyline& outline,
                                const std::vector<HeightScribble>& scribbles, double power) {
  std::vector<Vec2> at;
  std::vector<double> h;
  for (const auto& s : scribbles)
    for (const Vec2& p : s.path.size() >= 2 ? resample_polyline(s.path, 2.0) : s.path)
      at.push_back(p), h.push_back(s.height);
  if (at.empty()) return std::vector<double>(points.size(), 0.0);
  Polyline ring = outline;
  if (!ring.empty()) ring.push_back(ring.front());
  for (const Vec2& p : ring.size() >= 2 ? resample_polyline(ring, 2.0) : ring)
    at.push_back(p), h.push_back(0.0);
  std::vector<double> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double num = 0, den = 0;
    bool exact = false;
    for (std::size_t k = 0; k < at.size() && !exact; ++k) {
      const double d = distance(points[i], at[k]);
      if (d < 1e-9) {
        out[i] = h[k];
        exact = true;
        break;
      }
      const double w = 1.0 / std::pow(d, power);
      num += w * h[k], den += w;
    }
    if (!exact) out[i] = num / den;
  }
  return out;
}

}  // namespace inkflow
