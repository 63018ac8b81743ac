#include "core/animation/destined_region.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

bool DestinedRegion::contains(const Vec2& p) const {
  const Vec2 d = p - origin;
  const double a = dot(d, axis), b = dot(d, perp(axis));
  return a >= a0 && a <= a1 && b >= b0 && b <= b1;
}

Vec2 DestinedRegion::flow_out() const {
  return origin + axis * a1 + perp(axis) * (0.5 * (b0 + b1));
}

Vec2 DestinedRegion::flow_in() const {
  return origin + axis * a0 + perp(axis) * (0.5 * (b0 + b1));
}

namespace {

/// Region b lies downstream of a (rather than beside it): it runs the same way
/// and its flow-in valve is past a's middle.
bool downstream(const DestinedRegion& a, const DestinedRegion& b) {
  const double mid = 0.5 * (a.a0 + a.a1);
  return dot(a.axis, b.axis) > 0.5 && dot(b.flow_in() - a.origin, a.axis) > mid;
}

}  // namespace

std::vector<DestinedRegion> destined_regions(const std::vector<SkeletalStroke>& strokes,
                                             const PatternGroups& groups, const FlowGrid& field,
                                             const std::vector<unsigned char>& blocked,
                                             const DestinedRegionOptions& o) {
  std::vector<DestinedRegion> out(groups.groups.size());
  for (std::size_t g = 0; g < groups.groups.size(); ++g) {
    const auto& main = strokes[groups.groups[g].main];
    // The local flow direction: the field along the main stroke.
    Vec2 sum{0, 0};
    for (const Vec2& p : main.skeleton) sum = sum + field.sample(p);
    if (norm(sum) < 1e-9) sum = main.skeleton.back() - main.skeleton.front();
    if (norm(sum) < 1e-9) sum = {1, 0};
    DestinedRegion& r = out[g];
    r.axis = normalized(sum);
    r.origin = main.skeleton.front();
    r.a0 = r.b0 = 1e30;
    r.a1 = r.b1 = -1e30;
    for (int k : groups.groups[g].members())
      for (const Vec2& p : strokes[k].skeleton) {
        const Vec2 d = p - r.origin;
        const double a = dot(d, r.axis), b = dot(d, perp(r.axis));
        r.a0 = std::min(r.a0, a), r.a1 = std::max(r.a1, a);
        r.b0 = std::min(r.b0, b), r.b1 = std::max(r.b1, b);
      }
    r.a0 -= o.o_forward, r.a1 += o.o_forward;
    r.b0 -= o.o_perpendicular, r.b1 += o.o_perpendicular;
  }
  // Valves: trace on from each flow-out valve.
  const double step = 2.0;
  for (std::size_t g = 0; g < out.size(); ++g) {
    Vec2 p = out[g].flow_out();
    for (double travelled = 0; travelled < o.valve_reach; travelled += step) {
      if (field.blocked(p, blocked)) break;
      bool found = false;
      for (std::size_t h = 0; h < out.size() && !found; ++h)
        if (h != g && out[h].contains(p) && downstream(out[g], out[h])) {
          out[g].successor = static_cast<int>(h);
          found = true;
        }
      if (found) break;
      const Vec2 u = field.sample(p);
      if (norm(u) < 1e-6) break;
      p = p + normalized(u) * step;
    }
  }
  return out;
}

}  // namespace inkflow
