#include "core/animation/whirl_tracks.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

nlohmann::json WhirlTrackOptions::to_json() const {
  return {{"seeds", seeds},
          {"step", step},
          {"min_spacing", min_spacing},
          {"closure", closure},
          {"max_steps", max_steps}};
}

namespace {

double wrap(double x, double period) {
  if (period <= 0) return 0;
  x = std::fmod(x, period);
  return x < 0 ? x + period : x;
}

/// Index k with values[k] <= x < values[k + 1] (values increasing, values[0] = 0).
std::size_t segment_of(const std::vector<double>& values, double x) {
  const auto it = std::upper_bound(values.begin(), values.end(), x);
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - values.begin() - 1));
}

double min_distance(const Polyline& a, const Polyline& b) {
  double best = 1e30;
  for (std::size_t i = 0; i < a.size(); i += 4)
    for (std::size_t j = 0; j < b.size(); j += 4) best = std::min(best, distance(a[i], b[j]));
  return best;
}

}  // namespace

Vec2 ClosedTrack::at_arc(double s) const {
  INKFLOW_CHECK(points.size() >= 3);
  s = wrap(s, length);
  const std::size_t k = segment_of(arc, s);
  const std::size_t n = (k + 1) % points.size();
  const double end = k + 1 < arc.size() ? arc[k + 1] : length;
  const double u = end > arc[k] ? (s - arc[k]) / (end - arc[k]) : 0.0;
  return points[k] + (points[n] - points[k]) * u;
}

double ClosedTrack::arc_at_time(double t) const {
  t = wrap(t, period);
  const std::size_t k = segment_of(time, t);
  const double t1 = k + 1 < time.size() ? time[k + 1] : period;
  const double s1 = k + 1 < arc.size() ? arc[k + 1] : length;
  const double u = t1 > time[k] ? (t - time[k]) / (t1 - time[k]) : 0.0;
  return arc[k] + (s1 - arc[k]) * u;
}

double ClosedTrack::time_at_arc(double s) const {
  s = wrap(s, length);
  const std::size_t k = segment_of(arc, s);
  const double t1 = k + 1 < time.size() ? time[k + 1] : period;
  const double s1 = k + 1 < arc.size() ? arc[k + 1] : length;
  const double u = s1 > arc[k] ? (s - arc[k]) / (s1 - arc[k]) : 0.0;
  return time[k] + (t1 - time[k]) * u;
}

double ClosedTrack::project(const Vec2& p) const {
  double best = 1e30, s = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t n = (k + 1) % points.size();
    double t = 0;
    const double d = point_segment_distance(p, points[k], points[n], &t);
    if (d < best) best = d, s = arc[k] + t * distance(points[k], points[n]);
  }
  return wrap(s, length);
}

Polyline ClosedTrack::section(double s_end, double len, int n) const {
  INKFLOW_CHECK_GE(n, 2);
  Polyline out(n);
  for (int k = 0; k < n; ++k) out[k] = at_arc(s_end - len + len * k / (n - 1));
  return out;
}

std::vector<ClosedTrack> whirl_tracks(const FlowGrid& f, const CirculatingRegion& region,
                                      const WhirlTrackOptions& o) {
  INKFLOW_CHECK_GT(o.step, 0.0);
  std::vector<ClosedTrack> candidates;
  for (int i = 0; i < o.seeds; ++i) {
    const double r0 = region.radius * (i + 0.5) / o.seeds;
    const Vec2 start = region.centre + Vec2{r0, 0};
    ClosedTrack tr;
    tr.points.push_back(start);
    tr.arc.push_back(0), tr.time.push_back(0);
    Vec2 p = start;
    double winding = 0, prev_angle = std::atan2(p.y - region.centre.y, p.x - region.centre.x);
    bool closed = false;
    for (int s = 0; s < o.max_steps; ++s) {
      // Midpoint (RK2) step of fixed length along the field direction.
      const Vec2 u0 = f.sample(p);
      if (norm(u0) < 1e-4) break;
      const Vec2 mid = p + normalized(u0) * (0.5 * o.step);
      const Vec2 um = f.sample(mid);
      if (norm(um) < 1e-4) break;
      const Vec2 q = p + normalized(um) * o.step;
      if (distance(q, region.centre) > region.radius * 1.05) break;
      const double angle = std::atan2(q.y - region.centre.y, q.x - region.centre.x);
      double d = angle - prev_angle;
      if (d > M_PI) d -= 2 * M_PI;
      if (d < -M_PI) d += 2 * M_PI;
      winding += d, prev_angle = angle;
      const double dt = o.step / norm(um);
      if (std::abs(winding) >= 2 * M_PI) {
        // Back round: closed when the loop meets its start.
        const double gap = distance(q, start);
        closed = gap <= std::max(1.0, o.closure * r0);
        tr.length = tr.arc.back() + gap;
        tr.period = tr.time.back() + dt * gap / o.step;
        break;
      }
      tr.points.push_back(q);
      tr.arc.push_back(tr.arc.back() + o.step);
      tr.time.push_back(tr.time.back() + dt);
      p = q;
    }
    if (!closed || tr.points.size() < 8) continue;
    double rsum = 0;
    for (const Vec2& q : tr.points) rsum += distance(q, region.centre);
    tr.radius = rsum / tr.points.size();
    candidates.push_back(std::move(tr));
  }
  // Evenly spread, non-colliding: keep greedily from the inside out.
  std::sort(candidates.begin(), candidates.end(),
            [](const ClosedTrack& a, const ClosedTrack& b) { return a.radius < b.radius; });
  std::vector<ClosedTrack> kept;
  for (auto& c : candidates) {
    bool ok = true;
    for (const auto& k : kept) ok = ok && min_distance(c.points, k.points) >= o.min_spacing;
    if (ok) kept.push_back(std::move(c));
  }
  return kept;
}

}  // namespace inkflow
