#include "core/animation/ink_fading.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

const std::vector<double>& ink_alpha_map() {
  static const std::vector<double> map = [] {
    std::vector<double> m;
    for (int v = 10; v <= 180; v += 2) m.push_back(v / 180.0);
    for (int v = 178; v >= 0; v -= 2) m.push_back(v / 180.0);
    return m;
  }();
  return map;
}

double segment_step(std::size_t segments, const InkFadingOptions& o) {
  return segments == 0 ? 0.0 : std::min(o.segment_delay, o.max_total_delay / segments);
}

double fade_period(double length, const InkFadingOptions& o) {
  return std::min(o.max_period, o.base_period + o.period_per_pixel * std::max(0.0, length));
}

double fade_alpha(double t, double period) {
  const auto& m = ink_alpha_map();
  if (t < 0 || period <= 0) return 0.0;
  const double x = t / period * (m.size() - 1);
  if (x >= m.size() - 1) return 0.0;
  const std::size_t i = static_cast<std::size_t>(x);
  const double f = x - i;
  return m[i] * (1 - f) + m[i + 1] * f;
}

std::vector<double> fading_splits(const SkeletalStroke& s, const InkFadingOptions& o) {
  std::vector<double> splits{0.0};
  const Polyline& sk = s.skeleton;
  if (sk.size() < 3 || s.flow_path.control_points.size() < 2) {
    splits.push_back(s.length);
    return splits;
  }
  const Polyline flow = s.flow_path.sample(64);
  const std::vector<double> arc = cumulative_arc_length(sk);
  // Signed offset of each skeleton point from the flow path.
  std::vector<double> off(sk.size());
  for (std::size_t k = 0; k < sk.size(); ++k) {
    double best = 1e30, sign = 1;
    for (std::size_t q = 0; q + 1 < flow.size(); ++q) {
      double t = 0;
      const double d = point_segment_distance(sk[k], flow[q], flow[q + 1], &t);
      if (d < best) {
        best = d;
        sign = cross(flow[q + 1] - flow[q], sk[k] - flow[q]) >= 0 ? 1 : -1;
      }
    }
    off[k] = sign * best;
  }
  for (std::size_t k = 1; k + 1 < sk.size(); ++k) {
    const bool peak = off[k] > off[k - 1] && off[k] >= off[k + 1];
    const bool valley = off[k] < off[k - 1] && off[k] <= off[k + 1];
    if ((peak || valley) && arc[k] - splits.back() >= o.min_segment &&
        arc.back() - arc[k] >= o.min_segment)
      splits.push_back(arc[k]);
  }
  splits.push_back(arc.back());
  return splits;
}

double fade_cycle(const SkeletalStroke& s, const InkFadingOptions& o) {
  const double period = fade_period(s.length, o);
  const std::size_t segments = fading_splits(s, o).size() - 1;
  return period * (1.0 + segment_step(segments, o) * segments);
}

std::vector<double> stroke_alpha(const SkeletalStroke& s, double t, const InkFadingOptions& o) {
  return stroke_alpha(s, t, fading_splits(s, o), cumulative_arc_length(s.skeleton), o);
}

std::vector<double> stroke_alpha(const SkeletalStroke& s, double t,
                                 const std::vector<double>& splits, const std::vector<double>& arc,
                                 const InkFadingOptions& o) {
  const double period = fade_period(s.length, o);
  std::vector<double> alpha(s.skeleton.size(), 0.0);
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    // Segment index, and a smooth blend across each split so neighbouring
    // segments do not differ by a step.
    const auto it = std::upper_bound(splits.begin(), splits.end(), arc[k]);
    const double seg = std::clamp<double>(static_cast<double>(it - splits.begin()) - 1, 0.0,
                                          static_cast<double>(splits.size()) - 2);
    const std::size_t si = static_cast<std::size_t>(seg);
    const double a0 = splits[si], a1 = splits[si + 1];
    const double u = a1 > a0 ? (arc[k] - a0) / (a1 - a0) : 0.0;
    // Continuous delay along the stroke: segment start plus the fraction within it.
    const double delay = (si + u) * segment_step(splits.size() - 1, o) * period;
    alpha[k] = fade_alpha(t - delay, period);
  }
  return alpha;
}

}  // namespace inkflow
