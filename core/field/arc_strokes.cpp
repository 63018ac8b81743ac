#include "core/field/arc_strokes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace inkflow {

std::vector<ArcStroke> find_arc_strokes(const std::vector<SkeletalStroke>& strokes,
                                        const Rect& region, const ArcOptions& o) {
  std::vector<ArcStroke> out;
  const double rmax = o.max_radius * std::min(region.width, region.height);
  for (const auto& st : strokes) {
    const Polyline& p = st.skeleton;
    if (p.size() < 6) continue;
    // Kasa fit: x^2 + y^2 + D x + E y + F = 0 by least squares (centred data).
    double mx = 0, my = 0;
    for (const auto& q : p) mx += q.x, my += q.y;
    mx /= p.size(), my /= p.size();
    double suu = 0, suv = 0, svv = 0, suuu = 0, svvv = 0, suvv = 0, svuu = 0;
    for (const auto& q : p) {
      const double u = q.x - mx, v = q.y - my;
      suu += u * u, suv += u * v, svv += v * v;
      suuu += u * u * u, svvv += v * v * v, suvv += u * v * v, svuu += v * u * u;
    }
    const double det = suu * svv - suv * suv;
    if (std::abs(det) < 1e-9) continue;
    const double b1 = 0.5 * (suuu + suvv), b2 = 0.5 * (svvv + svuu);
    const double uc = (b1 * svv - b2 * suv) / det, vc = (suu * b2 - suv * b1) / det;
    const Vec2 c{uc + mx, vc + my};
    const double r = std::sqrt(uc * uc + vc * vc + (suu + svv) / p.size());
    if (!(r > 0) || r > rmax) continue;
    if (r < o.min_radius || r < o.min_radius_widths * st.mean_width) continue;
    double res = 0;
    for (const auto& q : p) res += (distance(q, c) - r) * (distance(q, c) - r);
    res = std::sqrt(res / p.size());
    if (res > o.max_residual * r) continue;
    // Angle covered, unwrapped along the stroke.
    double span = 0, total = 0;
    double prev = std::atan2(p[0].y - c.y, p[0].x - c.x);
    double lo = 0, hi = 0;
    for (std::size_t k = 1; k < p.size(); ++k) {
      const double a = std::atan2(p[k].y - c.y, p[k].x - c.x);
      total += wrap_angle(a - prev, 2 * std::numbers::pi);
      prev = a;
      lo = std::min(lo, total), hi = std::max(hi, total);
    }
    span = (hi - lo) * 180.0 / std::numbers::pi;
    if (span < o.min_span_deg) continue;
    out.push_back({st.id, c, r, span, st.mean_width});
  }
  return out;
}

namespace {

/// The rings group gi's arcs lie on: from the innermost out, an arc is a
/// ring of its own when its radius exceeds the last ring's by at least half
/// their widths' sum (ArcOptions::min_arcs).
int rings_of(const std::vector<ArcStroke>& arcs, const std::vector<int>& group, int gi) {
  std::vector<const ArcStroke*> members;
  for (std::size_t a = 0; a < arcs.size(); ++a)
    if (group[a] == gi) members.push_back(&arcs[a]);
  std::sort(members.begin(), members.end(),
            [](const ArcStroke* a, const ArcStroke* b) { return a->radius < b->radius; });
  int rings = 0;
  const ArcStroke* last = nullptr;
  for (const ArcStroke* a : members)
    if (!last || a->radius - last->radius >= 0.5 * (a->width + last->width)) ++rings, last = a;
  return rings;
}

}  // namespace

std::vector<CirculatingRegion> regions_from_arcs(const std::vector<ArcStroke>& arcs,
                                                 std::vector<CirculatingRegion> existing,
                                                 const FlowGrid& stream,
                                                 const std::vector<unsigned char>& solid,
                                                 const std::vector<Vec2>& obstacle_centres,
                                                 const Vec2& direction, const ArcOptions& o) {
  const Vec2 g = normalized(direction);
  // Clusters by vote: the arc whose centre the most other arcs (weighted by
  // span) agree with seeds a cluster of the arcs centred near it; repeat.
  std::vector<int> group(arcs.size(), -1);
  int groups = 0;
  auto near = [&](std::size_t a, std::size_t b) {
    return distance(arcs[a].centre, arcs[b].centre) <=
           o.cluster * std::min(arcs[a].radius, arcs[b].radius);
  };
  for (;;) {
    double best_vote = 0;
    std::size_t best = arcs.size();
    for (std::size_t a = 0; a < arcs.size(); ++a) {
      if (group[a] >= 0) continue;
      double vote = 0;
      for (std::size_t b = 0; b < arcs.size(); ++b)
        if (group[b] < 0 && near(a, b)) vote += arcs[b].span_deg;
      if (vote > best_vote) best_vote = vote, best = a;
    }
    // A cluster spans at most its seed's vote, and the votes only fall as
    // arcs are taken: once the best is under the 180 degrees a whirl needs
    // (below), no cluster left is one (a net's thousands of arcs).
    if (best == arcs.size() || best_vote < 180.0) break;
    for (std::size_t b = 0; b < arcs.size(); ++b)
      if (group[b] < 0 && near(best, b)) group[b] = groups;
    group[best] = groups;
    ++groups;
  }
  for (int gi = 0; gi < groups; ++gi) {
    // Arcs much wider than the cluster's median are strokes passing by.
    std::vector<double> radii;
    for (std::size_t a = 0; a < arcs.size(); ++a)
      if (group[a] == gi) radii.push_back(arcs[a].radius);
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    const double median_r = radii[radii.size() / 2];
    for (std::size_t a = 0; a < arcs.size(); ++a)
      if (group[a] == gi && arcs[a].radius > 2.2 * median_r) group[a] = -2;
    Vec2 c{0, 0};
    double wsum = 0, rmax = 0, span_total = 0;
    std::vector<int> ids;
    for (std::size_t a = 0; a < arcs.size(); ++a) {
      if (group[a] != gi) continue;
      const double w = arcs[a].span_deg;
      c += arcs[a].centre * w;
      wsum += w;
      rmax = std::max(rmax, arcs[a].radius);
      span_total += arcs[a].span_deg;
      ids.push_back(arcs[a].stroke);
    }
    if (static_cast<int>(ids.size()) < o.min_arcs) continue;
    if (span_total < 180.0) continue;
    if (rings_of(arcs, group, gi) < o.min_arcs) continue;
    CirculatingRegion reg;
    reg.centre = c / wsum;
    if (!solid.empty() && stream.region.contains(reg.centre)) {
      const Vec2 gq = stream.to_grid(reg.centre);
      const int i = std::clamp(static_cast<int>(std::lround(gq.x)), 0, stream.nx - 1);
      const int j = std::clamp(static_cast<int>(std::lround(gq.y)), 0, stream.ny - 1);
      if (solid[stream.index(i, j)]) continue;
    }
    reg.radius = o.region_scale * rmax;
    reg.strokes = ids;
    bool inside_existing = false;
    for (auto& e : existing) {
      const double d = distance(e.centre, reg.centre);
      if (d < e.radius) {
        // Centred inside a region already found (by the index or by more
        // arcs): the same whirl; keep the larger extent.
        e.radius = std::max(e.radius, reg.radius);
        for (int id : ids)
          if (std::find(e.strokes.begin(), e.strokes.end(), id) == e.strokes.end())
            e.strokes.push_back(id);
        inside_existing = true;
      } else if (d < reg.radius) {
        // A wider bend centred outside a whirl already found, whose disc
        // would take the whirl in: the stream bending round it, not a second
        // whirl (it would overwrite the first one's extent).
        inside_existing = true;
      }
    }
    if (inside_existing) continue;
    reg.spin = stream_side_spin(reg, stream, obstacle_centres, g);
    existing.push_back(std::move(reg));
  }
  return existing;
}

}  // namespace inkflow
