#include "core/skeletal_deform.h"

#include <algorithm>

#include "core/error.h"

namespace inkflow {

std::vector<Vec2> skeletal_coordinates(const std::vector<Vec2>& points, const Polyline& curve) {
  INKFLOW_CHECK_GE(curve.size(), 2u);
  const auto arc = cumulative_arc_length(curve);
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    double best = 1e300, s = 0, t = 0;
    for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
      double u = 0;
      const double d = point_segment_distance(p, curve[k], curve[k + 1], &u);
      if (d < best) {
        best = d;
        const Vec2 tan = normalized(curve[k + 1] - curve[k]);
        s = arc[k] + u * (arc[k + 1] - arc[k]);
        t = dot(p - (curve[k] + (curve[k + 1] - curve[k]) * u), perp(tan));
      }
    }
    out.push_back({s, t});
  }
  return out;
}

std::vector<Vec2> deform_along(const std::vector<Vec2>& skeletal, const Polyline& curve) {
  INKFLOW_CHECK_GE(curve.size(), 2u);
  const auto arc = cumulative_arc_length(curve);
  std::vector<Vec2> out;
  out.reserve(skeletal.size());
  for (const auto& st : skeletal) {
    const double s = st.x;
    std::size_t seg = std::upper_bound(arc.begin(), arc.end(), s) - arc.begin();
    seg = std::clamp<std::size_t>(seg == 0 ? 0 : seg - 1, 0, curve.size() - 2);
    const double len = arc[seg + 1] - arc[seg];
    const double t = len > 0 ? (s - arc[seg]) / len : 0.0;
    const Vec2 tangent = normalized(curve[seg + 1] - curve[seg]);
    out.push_back(curve[seg] + (curve[seg + 1] - curve[seg]) * t + perp(tangent) * st.y);
  }
  return out;
}

}  // namespace inkflow
