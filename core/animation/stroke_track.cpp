#include "core/animation/stroke_track.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

Polyline StrokeTrack::at(double t) const {
  INKFLOW_CHECK(!steps.empty());
  if (t <= times.front()) return steps.front();
  if (t >= times.back()) return steps.back();
  const std::size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
  const double span = times[k + 1] - times[k];
  const double u = span > 0 ? (t - times[k]) / span : 0.0;
  Polyline out(steps[k].size());
  for (std::size_t q = 0; q < out.size(); ++q)
    out[q] = steps[k][q] + (steps[k + 1][q] - steps[k][q]) * u;
  return out;
}

StrokeTrack build_stroke_track(const Polyline& control, const FlowGrid& f,
                               const std::vector<unsigned char>& blocked,
                               const StrokeTrackOptions& o,
                               const std::function<bool(const Vec2&)>& inside) {
  auto stop = [&](const Vec2& p) { return f.blocked(p, blocked) || (inside && !inside(p)); };
  INKFLOW_CHECK_GE(control.size(), 2u);
  const double spacing = std::max(1.0, polyline_length(control) / (control.size() - 1));
  // How much of a step the moving end can take: it is checked every
  // sub_step px along the way (a whole step is the control spacing, tens to
  // hundreds of px, and may not jump an obstacle), and stops before the
  // first position that is blocked. along(s): the end after a fraction s.
  const int subs = std::max(1, static_cast<int>(std::ceil(spacing / o.sub_step)));
  auto free_fraction = [&](const auto& along) {
    for (int i = 1; i <= subs; ++i)
      if (stop(along(static_cast<double>(i) / subs))) return static_cast<double>(i - 1) / subs;
    return 1.0;
  };
  // Forward: the head moves along the field, the others take their successor's place.
  std::vector<Polyline> fwd{control};
  std::vector<double> tf{0.0};
  while (tf.back() < o.max_frames) {
    const Polyline& p = fwd.back();
    const Vec2 u = f.sample(p.back());
    const double speed = norm(u);
    if (speed < o.min_speed) break;
    const Vec2 head = p.back();
    const double a = free_fraction([&](double s) { return head + u * (s * spacing / speed); });
    if (a <= 0) break;
    // A whole step takes each point to its successor's place; a part of one
    // (the head reaching an obstacle or the region's edge) goes that part.
    Polyline q(p.size());
    for (std::size_t k = 0; k + 1 < p.size(); ++k) q[k] = p[k] + (p[k + 1] - p[k]) * a;
    q.back() = head + u * (a * spacing / speed);
    fwd.push_back(std::move(q));
    tf.push_back(tf.back() + a * spacing / speed);
    if (a < 1) break;
  }
  // Backward: the tail moves against the field, the others take their predecessor's place.
  std::vector<Polyline> back;
  std::vector<double> tb;
  Polyline p = control;
  double t = 0;
  while (-t < o.max_frames) {
    const Vec2 u = f.sample(p.front());
    const double speed = norm(u);
    if (speed < o.min_speed) break;
    const Vec2 tail = p.front();
    const double a = free_fraction([&](double s) { return tail - u * (s * spacing / speed); });
    if (a <= 0) break;
    Polyline q(p.size());
    for (std::size_t k = p.size() - 1; k > 0; --k) q[k] = p[k] + (p[k - 1] - p[k]) * a;
    q.front() = tail - u * (a * spacing / speed);
    t -= a * spacing / speed;
    back.push_back(q);
    tb.push_back(t);
    p = std::move(q);
    if (a < 1) break;
  }
  StrokeTrack tr;
  for (std::size_t k = back.size(); k-- > 0;) {
    tr.steps.push_back(back[k]);
    tr.times.push_back(tb[k]);
  }
  tr.painted = static_cast<int>(tr.steps.size());
  tr.steps.insert(tr.steps.end(), fwd.begin(), fwd.end());
  tr.times.insert(tr.times.end(), tf.begin(), tf.end());
  return tr;
}

}  // namespace inkflow
