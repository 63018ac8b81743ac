#include "core/edit_gestures.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace inkflow {

std::optional<Scribble> scribble_from_drag(const std::vector<DragSample>& drag,
                                           const ScribbleGestureOptions& o) {
  INKFLOW_CHECK(o.radius > 0 && o.min_speed > 0 && o.max_speed >= o.min_speed);
  if (drag.size() < 2) return std::nullopt;
  Polyline path;
  for (const DragSample& s : drag) path.push_back(s.position);
  const double length = polyline_length(path);
  if (length < 2) return std::nullopt;
  std::vector<cv::Point2f> in, out;
  for (const Vec2& p : path) in.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  cv::approxPolyDP(in, out, o.simplify, false);
  Scribble s;
  for (const auto& p : out) s.path.push_back({p.x, p.y});
  if (s.path.size() < 2) s.path = {path.front(), path.back()};
  const double duration = drag.back().time - drag.front().time;
  s.speed = duration > 0
                ? std::clamp(length / duration * o.speed_per_drag, o.min_speed, o.max_speed)
                : o.max_speed;
  s.radius = o.radius;
  return s;
}

CirculatingRegion whirl_from_drag(const Vec2& centre, const Polyline& drag, int default_spin,
                                  bool radiant, double min_radius) {
  INKFLOW_CHECK(default_spin == 1 || default_spin == -1);
  CirculatingRegion w;
  w.centre = centre;
  w.radiant = radiant;
  w.spin = default_spin;
  double reach = 0, sweep = 0;
  for (std::size_t k = 0; k < drag.size(); ++k) {
    reach = std::max(reach, norm(drag[k] - centre));
    if (k == 0) continue;
    const Vec2 a = drag[k - 1] - centre, b = drag[k] - centre;
    if (norm(a) < 1 || norm(b) < 1) continue;  // too near the centre to have a direction
    // y down: a positive angle step turns clockwise on screen.
    sweep += std::atan2(a.x * b.y - a.y * b.x, dot(a, b));
  }
  w.radius = std::max(reach, min_radius);
  if (std::abs(sweep) >= 20 * std::numbers::pi / 180) w.spin = sweep > 0 ? 1 : -1;
  return w;
}

}  // namespace inkflow
