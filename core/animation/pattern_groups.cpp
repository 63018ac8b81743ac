#include "core/animation/pattern_groups.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/animation/snake_advection.h"
#include "core/error.h"

namespace inkflow {

std::vector<int> StrokeGroup::members() const {
  std::vector<int> m{main};
  m.insert(m.end(), transition.begin(), transition.end());
  m.insert(m.end(), decoration.begin(), decoration.end());
  return m;
}

nlohmann::json PatternGroups::to_json() const {
  nlohmann::json g = nlohmann::json::array();
  for (const auto& s : groups)
    g.push_back({{"main", s.main}, {"transition", s.transition}, {"decoration", s.decoration}});
  nlohmann::json c = nlohmann::json::array();
  for (const auto& s : circulating)
    c.push_back({{"region", s.region}, {"ripples", s.ripples}, {"strokes", s.strokes}});
  return {{"groups", g}, {"circulating", c}};
}

namespace {

/// Is the point within half of N_stroke (the swept square's half side,
/// Chebyshev-like: we use the Euclidean distance to the path) of the path?
bool in_tube(const Vec2& p, const Polyline& path, double half) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    if (point_segment_distance(p, path[k], path[k + 1]) <= half) return true;
  return path.size() == 1 && distance(p, path[0]) <= half;
}

struct Box {
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  void add(const Vec2& p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  bool hits(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

Box box_of(const Polyline& p, double pad = 0) {
  Box b;
  for (const auto& q : p) b.add(q);
  b.x0 -= pad, b.y0 -= pad, b.x1 += pad, b.y1 += pad;
  return b;
}

/// Exactly n points evenly spaced in arc length along p (ends included).
Polyline resample_n(const Polyline& p, int n) {
  if (p.size() < 2) return Polyline(n, p.empty() ? Vec2(0, 0) : p[0]);
  const std::vector<double> arc = cumulative_arc_length(p);
  const double len = arc.back();
  Polyline r(n);
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double t = len * k / (n - 1);
    while (seg + 2 < p.size() && arc[seg + 1] < t) ++seg;
    const double span = arc[seg + 1] - arc[seg];
    const double f = span > 0 ? std::clamp((t - arc[seg]) / span, 0.0, 1.0) : 0.0;
    r[k] = p[seg] + (p[seg + 1] - p[seg]) * f;
  }
  return r;
}

/// Mean distance after the best rigid (rotation + translation) alignment of a onto b (same size).
double procrustes(const Polyline& a, const Polyline& b) {
  const std::size_t n = a.size();
  Vec2 ca{0, 0}, cb{0, 0};
  for (std::size_t i = 0; i < n; ++i) ca += a[i], cb += b[i];
  ca = ca / static_cast<double>(n), cb = cb / static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = a[i] - ca, q = b[i] - cb;
    sxx += p.x * q.x + p.y * q.y;
    sxy += p.x * q.y - p.y * q.x;
  }
  const double ang = std::atan2(sxy, sxx);
  const double c = std::cos(ang), s = std::sin(ang);
  double err = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = a[i] - ca;
    const Vec2 r{c * p.x - s * p.y, s * p.x + c * p.y};
    err += distance(r, b[i] - cb);
  }
  return err / n;
}

}  // namespace

double registration_error(const Polyline& stroke, const Polyline& main) {
  const double ls = polyline_length(stroke), lm = polyline_length(main);
  if (ls <= 0 || lm <= 0) return 0;
  const int n = 12;
  const Polyline a = resample_n(stroke, n);
  if (ls >= 0.98 * lm) return procrustes(a, resample_n(main, n));
  // Slide a window of the stroke's length along the main path (n points per
  // window, taken from a fine resampling of the main path).
  const int fine = 400;
  const Polyline dense = resample_n(main, fine + 1);
  const double ds = lm / fine;
  const int w = std::max(1, static_cast<int>(std::lround(ls / ds)));
  double best = 1e30;
  for (int start = 0; start + w <= fine; start += std::max(1, w / 8)) {
    Polyline window(n);
    for (int k = 0; k < n; ++k) {
      const double t = start + static_cast<double>(w) * k / (n - 1);
      const int i = std::min(fine - 1, static_cast<int>(t));
      window[k] = dense[i] + (dense[i + 1] - dense[i]) * (t - i);
    }
    best = std::min(best, procrustes(a, window));
  }
  return best;
}

PatternGroups group_strokes(const std::vector<SkeletalStroke>& strokes, const FlowGrid& field,
                            const std::vector<CirculatingRegion>& regions,
                            const PatternGroupOptions& o) {
  PatternGroups out;
  const int n = static_cast<int>(strokes.size());
  out.group_of.assign(n, -1);
  // Circulating and ripple strokes are kept apart.
  std::vector<char> circulating(n, 0);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    CirculatingGroup g;
    g.region = static_cast<int>(r);
    g.ripples = regions[r].radiant;
    for (int id : regions[r].strokes)
      for (int k = 0; k < n; ++k)
        if (strokes[k].id == id && !circulating[k]) {
          circulating[k] = 1;
          g.strokes.push_back(k);
        }
    if (g.ripples)
      std::sort(g.strokes.begin(), g.strokes.end(), [&](int a, int b) {
        auto d = [&](int k) {
          double s = 0;
          for (const auto& p : strokes[k].skeleton) s += distance(p, regions[r].centre);
          return s / std::max<std::size_t>(1, strokes[k].skeleton.size());
        };
        return d(a) < d(b);
      });
    if (!g.strokes.empty()) out.circulating.push_back(std::move(g));
  }
  // Streaming strokes by length, longest first; flow paths oriented downstream.
  std::vector<int> order;
  std::vector<Polyline> path(n);
  for (int k = 0; k < n; ++k) {
    if (circulating[k]) continue;
    order.push_back(k);
    path[k] = orient_downstream(strokes[k].flow_path.control_points, field);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return strokes[a].length > strokes[b].length; });
  std::vector<char> grouped(n, 0);
  const double half = 0.5 * o.n_stroke;
  for (int m : order) {
    if (grouped[m] || strokes[m].length <= o.t_main) continue;
    // A new group round the longest remaining candidate.
    StrokeGroup g;
    g.main = m;
    grouped[m] = 1;
    const int gi = static_cast<int>(out.groups.size());
    out.group_of[m] = gi;
    const Polyline tube = resample_polyline(strokes[m].flow_path.sample(32), 2.0);
    const Box region = box_of(tube, half);
    for (int k : order) {
      if (grouped[k]) continue;
      // Advect the candidate along the field until it meets the main stroke.
      Polyline p = path[k];
      const double step = std::max(1.0, strokes[k].length / std::max<std::size_t>(1, p.size() - 1));
      bool joined = false;
      for (int s = 0; s <= o.max_advect_steps && !joined; ++s) {
        if (box_of(p).hits(region))
          for (const auto& q : p)
            if (in_tube(q, tube, half)) {
              joined = true;
              break;
            }
        if (!joined) p = advect_snake(p, field, step);
      }
      if (!joined) continue;
      grouped[k] = 1;
      out.group_of[k] = gi;
      (strokes[k].length >= o.transition_fraction * strokes[m].length ? g.transition : g.decoration)
          .push_back(k);
    }
    out.groups.push_back(std::move(g));
  }
  // The rest join the group whose main stroke they match best.
  if (!out.groups.empty()) {
    for (int k : order) {
      if (grouped[k]) continue;
      const Polyline pk = strokes[k].flow_path.sample(16);
      Vec2 ck{0, 0};
      for (const auto& q : pk) ck += q;
      ck = ck / static_cast<double>(pk.size());
      double best = 1e30;
      int bg = 0;
      for (std::size_t gi = 0; gi < out.groups.size(); ++gi) {
        const auto& ms = strokes[out.groups[gi].main];
        const Polyline pm = ms.flow_path.sample(32);
        double dmin = 1e30;
        for (std::size_t q = 0; q + 1 < pm.size(); ++q)
          dmin = std::min(dmin, point_segment_distance(ck, pm[q], pm[q + 1]));
        const double cost = registration_error(pk, pm) / std::max(1.0, strokes[k].length) +
                            o.distance_weight * dmin / std::max(1.0, ms.length);
        if (cost < best) best = cost, bg = static_cast<int>(gi);
      }
      auto& g = out.groups[bg];
      out.group_of[k] = bg;
      (strokes[k].length >= o.transition_fraction * strokes[g.main].length ? g.transition
                                                                           : g.decoration)
          .push_back(k);
    }
  } else {
    // No stroke long enough to lead: the longest one leads them all.
    if (!order.empty()) {
      StrokeGroup g;
      g.main = order[0];
      for (std::size_t i = 1; i < order.size(); ++i) g.decoration.push_back(order[i]);
      for (int k : order) out.group_of[k] = 0;
      out.groups.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace inkflow
