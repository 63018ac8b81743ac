#include "core/animation/whirl_tracks.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"

namespace inkflow {

namespace {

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
  s = wrap_into_period(s, length);
  const std::size_t k = segment_of(arc, s);
  const std::size_t n = (k + 1) % points.size();
  const double end = k + 1 < arc.size() ? arc[k + 1] : length;
  const double u = end > arc[k] ? (s - arc[k]) / (end - arc[k]) : 0.0;
  return points[k] + (points[n] - points[k]) * u;
}

namespace {

/// Round a closed loop: maps x in [0, x_total) on the increasing values xs
/// (xs[0] = 0) to the matching value on ys (ys[0] = 0, y_total at the end),
/// linearly between loop points.
double map_round(const std::vector<double>& xs, double x_total, const std::vector<double>& ys,
                 double y_total, double x) {
  x = wrap_into_period(x, x_total);
  const std::size_t k = segment_of(xs, x);
  const double x1 = k + 1 < xs.size() ? xs[k + 1] : x_total;
  const double y1 = k + 1 < ys.size() ? ys[k + 1] : y_total;
  const double u = x1 > xs[k] ? (x - xs[k]) / (x1 - xs[k]) : 0.0;
  return ys[k] + (y1 - ys[k]) * u;
}

}  // namespace

double ClosedTrack::arc_at_time(double t) const {
  return map_round(time, period, arc, length, t);
}

double ClosedTrack::time_at_arc(double s) const {
  return map_round(arc, length, time, period, s);
}

double ClosedTrack::project(const Vec2& p) const {
  double best = 1e30, s = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::size_t n = (k + 1) % points.size();
    double t = 0;
    const double d = point_segment_distance(p, points[k], points[n], &t);
    if (d < best) best = d, s = arc[k] + t * distance(points[k], points[n]);
  }
  return wrap_into_period(s, length);
}

Polyline ClosedTrack::section(double s_end, double len, int n) const {
  INKFLOW_CHECK_GE(n, 2);
  Polyline out(n);
  for (int k = 0; k < n; ++k) out[k] = at_arc(s_end - len + len * k / (n - 1));
  return out;
}

namespace {

/// The velocity a particle follows: the field, or (whirling) only its turn
/// round the centre, at least 0.05 px/frame, the way the whirl spins.
Vec2 velocity(const FlowGrid& f, const CirculatingRegion& region, const Vec2& p, bool whirling) {
  const Vec2 u = f.sample(p);
  if (!whirling) return u;
  const Vec2 r = p - region.centre;
  if (norm(r) < 1e-9) return {0, 0};
  // Clockwise on screen (y down) is the direction of increasing angle.
  const Vec2 t = normalized(Vec2{-r.y, r.x}) * static_cast<double>(region.spin >= 0 ? 1 : -1);
  return t * std::max(0.05, std::abs(dot(u, t)));
}

/// Traces one particle from start round the whirl; nothing when it does not
/// close. whirling: follow only the field's turn round the centre.
std::optional<ClosedTrack> trace_loop(const FlowGrid& f, const CirculatingRegion& region,
                                      const Vec2& start, const WhirlTrackOptions& o,
                                      bool whirling) {
  const double r0 = distance(start, region.centre);
  ClosedTrack tr;
  tr.points.push_back(start);
  tr.arc.push_back(0), tr.time.push_back(0);
  Vec2 p = start;
  double winding = 0, prev_angle = std::atan2(p.y - region.centre.y, p.x - region.centre.x);
  bool closed = false;
  for (int s = 0; s < o.max_steps; ++s) {
    // Midpoint (RK2) step of fixed length along the field direction.
    const Vec2 u0 = velocity(f, region, p, whirling);
    if (norm(u0) < 1e-4) break;
    const Vec2 mid = p + normalized(u0) * (0.5 * o.step);
    const Vec2 um = velocity(f, region, mid, whirling);
    if (norm(um) < 1e-4) break;
    const Vec2 q = p + normalized(um) * o.step;
    if (distance(q, region.centre) > region.radius * 1.05) break;
    const double angle = std::atan2(q.y - region.centre.y, q.x - region.centre.x);
    double d = angle - prev_angle;
    if (d > M_PI) d -= 2 * M_PI;
    if (d < -M_PI) d += 2 * M_PI;
    winding += d, prev_angle = angle;
    // Travel time at the field's speed, but no faster than max_turn round the
    // centre (harmonic whirls spin fast at their cores).
    const double dt =
        o.step / std::min(norm(um), std::max(1e-3, o.max_turn * distance(mid, region.centre)));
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
  if (!closed || tr.points.size() < 8) return std::nullopt;
  double rsum = 0;
  for (const Vec2& q : tr.points) rsum += distance(q, region.centre);
  tr.radius = rsum / tr.points.size();
  return tr;
}

}  // namespace

std::vector<ClosedTrack> whirl_tracks(const FlowGrid& f, const CirculatingRegion& region,
                                      const WhirlTrackOptions& o,
                                      const std::vector<Vec2>& through) {
  INKFLOW_CHECK_GT(o.step, 0.0);
  std::vector<ClosedTrack> kept;
  auto keep = [&](ClosedTrack&& c) {
    for (const auto& k : kept)
      if (min_distance(c.points, k.points) < o.min_spacing) return;
    kept.push_back(std::move(c));
  };
  // Through the strokes first, then evenly spread along a radius. Where the
  // field's own streamline does not close (the stream blends into the whirl
  // there), the track follows the field's turn round the centre.
  auto trace = [&](const Vec2& p) {
    auto t = trace_loop(f, region, p, o, false);
    return t ? t : trace_loop(f, region, p, o, true);
  };
  for (const Vec2& p : through)
    if (auto t = trace(p)) keep(std::move(*t));
  for (int i = 0; i < o.seeds; ++i) {
    const double r0 = region.radius * (i + 0.5) / o.seeds;
    if (auto t = trace(region.centre + Vec2{r0, 0})) keep(std::move(*t));
  }
  std::sort(kept.begin(), kept.end(),
            [](const ClosedTrack& a, const ClosedTrack& b) { return a.radius < b.radius; });
  return kept;
}

}  // namespace inkflow
