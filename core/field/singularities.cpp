#include "core/field/singularities.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap(double a, double period) {
  while (a > 0.5 * period) a -= period;
  while (a <= -0.5 * period) a += period;
  return a;
}

FlowGrid gaussian_smooth(const FlowGrid& f, double sigma) {
  if (sigma <= 0) return f;
  const int r = static_cast<int>(std::ceil(2.5 * sigma));
  std::vector<double> k(2 * r + 1);
  for (int d = -r; d <= r; ++d) k[d + r] = std::exp(-0.5 * d * d / (sigma * sigma));
  FlowGrid t = f, o = f;
  for (int pass = 0; pass < 2; ++pass) {
    const FlowGrid& src = pass == 0 ? f : t;
    FlowGrid& dst = pass == 0 ? t : o;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        double su = 0, sv = 0, sw = 0;
        for (int d = -r; d <= r; ++d) {
          const int a = pass == 0 ? i + d : i, b = pass == 0 ? j : j + d;
          if (a < 0 || b < 0 || a >= f.nx || b >= f.ny) continue;
          const std::size_t c = static_cast<std::size_t>(b) * f.nx + a;
          su += k[d + r] * src.u[c], sv += k[d + r] * src.v[c], sw += k[d + r];
        }
        const std::size_t c = static_cast<std::size_t>(j) * f.nx + i;
        dst.u[c] = static_cast<float>(su / sw), dst.v[c] = static_cast<float>(sv / sw);
      }
  }
  return o;
}

/// Direction angle of a cell: for axial fields half the stored angle.
double cell_angle(const FlowGrid& f, std::size_t c, bool axial) {
  const double a = std::atan2(f.v[c], f.u[c]);
  return axial ? 0.5 * a : a;
}

/// The spin under which the side of the whirl next to the main stream moves
/// with the stream (see find_circulating_regions).
int whirl_spin(const CirculatingRegion& reg, const FlowGrid& stream,
               const std::vector<Vec2>& obstacle_centres, const Vec2& g) {
  Vec2 stream_side{0, 0};
  const Vec2 n = perp(g);
  double best = 1e30;
  for (const auto& oc : obstacle_centres) {
    const Vec2 d = reg.centre - oc;
    const double along = dot(d, g);
    if (along <= 0) continue;  // not upstream
    const double dist = norm(d);
    if (dist < best) {
      best = dist;
      const double off = dot(d, n);
      stream_side = off >= 0 ? n : -n;  // away from the obstacle's wake axis
    }
  }
  if (norm(stream_side) == 0) {
    auto speed_at = [&](const Vec2& p) { return norm(stream.sample(p)); };
    const double a = speed_at(reg.centre + n * (1.5 * reg.radius));
    const double b = speed_at(reg.centre - n * (1.5 * reg.radius));
    stream_side = a >= b ? n : -n;
  }
  // Velocity at centre + r e is spin * perp(e) * speed; want it along g at e = stream_side.
  return dot(perp(stream_side), g) >= 0 ? 1 : -1;
}

}  // namespace

nlohmann::json ArcOptions::to_json() const {
  return {{"min_span_deg", min_span_deg}, {"max_residual", max_residual},
          {"max_radius", max_radius},     {"cluster", cluster},
          {"min_arcs", min_arcs},         {"region_scale", region_scale}};
}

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
      total += wrap(a - prev, 2 * kPi);
      prev = a;
      lo = std::min(lo, total), hi = std::max(hi, total);
    }
    span = (hi - lo) * 180.0 / kPi;
    if (span < o.min_span_deg) continue;
    out.push_back({st.id, c, r, span});
  }
  return out;
}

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
    if (best == arcs.size()) break;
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
    double wsum = 0, rmax = 0, span_max = 0, span_total = 0;
    std::vector<int> ids;
    for (std::size_t a = 0; a < arcs.size(); ++a) {
      if (group[a] != gi) continue;
      const double w = arcs[a].span_deg;
      c += arcs[a].centre * w;
      wsum += w;
      rmax = std::max(rmax, arcs[a].radius);
      span_max = std::max(span_max, arcs[a].span_deg);
      span_total += arcs[a].span_deg;
      ids.push_back(arcs[a].stroke);
    }
    if (static_cast<int>(ids.size()) < o.min_arcs && span_max < 150.0) continue;
    if (span_total < 180.0) continue;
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
    for (auto& e : existing)
      if (distance(e.centre, reg.centre) < std::max(e.radius, reg.radius)) {
        // The arcs confirm a region the index found: keep the larger extent.
        e.radius = std::max(e.radius, reg.radius);
        for (int id : ids)
          if (std::find(e.strokes.begin(), e.strokes.end(), id) == e.strokes.end())
            e.strokes.push_back(id);
        inside_existing = true;
      }
    if (inside_existing) continue;
    reg.spin = whirl_spin(reg, stream, obstacle_centres, g);
    existing.push_back(std::move(reg));
  }
  return existing;
}

std::string to_string(SingularityKind k) {
  switch (k) {
    case SingularityKind::kCentre:
      return "centre";
    case SingularityKind::kFocus:
      return "focus";
    case SingularityKind::kNode:
      return "node";
    case SingularityKind::kSaddle:
      return "saddle";
  }
  return "?";
}

nlohmann::json SingularityOptions::to_json() const {
  return {
      {"smoothing", smoothing}, {"merge_distance", merge_distance}, {"ring_radius", ring_radius}};
}

nlohmann::json CirculationOptions::to_json() const {
  return {{"tangential_cos", tangential_cos},     {"ring_fraction", ring_fraction},
          {"min_radius_cells", min_radius_cells}, {"max_radius_cells", max_radius_cells},
          {"stroke_inside", stroke_inside},       {"min_strokes", min_strokes},
          {"min_turn_deg", min_turn_deg},         {"min_radius", min_radius}};
}

double poincare_index(const FlowGrid& f, int i, int j, bool axial) {
  INKFLOW_CHECK(i >= 0 && j >= 0 && i + 1 < f.nx && j + 1 < f.ny);
  const std::size_t c[4] = {
      static_cast<std::size_t>(f.index(i, j)), static_cast<std::size_t>(f.index(i + 1, j)),
      static_cast<std::size_t>(f.index(i + 1, j + 1)), static_cast<std::size_t>(f.index(i, j + 1))};
  double total = 0;
  for (int k = 0; k < 4; ++k) {
    const double a = cell_angle(f, c[k], axial), b = cell_angle(f, c[(k + 1) % 4], axial);
    total += wrap(b - a, axial ? kPi : 2 * kPi);
  }
  return total / (2 * kPi);
}

std::vector<Singularity> find_singularities(const FlowGrid& field_in, bool axial,
                                            const std::vector<unsigned char>& solid,
                                            const SingularityOptions& o) {
  const FlowGrid f = gaussian_smooth(field_in, o.smoothing);
  const int nx = f.nx, ny = f.ny;
  auto is_solid = [&](int i, int j) {
    return !solid.empty() && solid[static_cast<std::size_t>(j) * nx + i];
  };
  struct Hit {
    double x, y;
    int index;
    int count;
  };
  std::vector<Hit> hits;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if (is_solid(i, j) || is_solid(i + 1, j) || is_solid(i, j + 1) || is_solid(i + 1, j + 1))
        continue;
      bool zero = false;
      for (int d = 0; d < 4; ++d) {
        const std::size_t c = f.index(i + (d & 1), j + (d >> 1));
        if (std::hypot(f.u[c], f.v[c]) < 1e-6) zero = true;
      }
      if (zero) continue;
      const double idx = poincare_index(f, i, j, axial);
      const int rounded = static_cast<int>(std::lround(idx));
      if (rounded != 1 && rounded != -1) continue;
      if (std::abs(idx - rounded) > 0.25) continue;
      const double x = i + 0.5, y = j + 0.5;
      bool merged = false;
      for (auto& h : hits)
        if (h.index == rounded &&
            std::hypot(h.x / h.count - x, h.y / h.count - y) < o.merge_distance) {
          h.x += x, h.y += y, ++h.count;
          merged = true;
          break;
        }
      if (!merged) hits.push_back({x, y, rounded, 1});
    }
  std::vector<Singularity> out;
  for (const auto& h : hits) {
    const double gx = h.x / h.count, gy = h.y / h.count;
    Singularity s;
    s.index = h.index;
    s.position = {f.region.x + (gx + 0.5) * f.cell_width(),
                  f.region.y + (gy + 0.5) * f.cell_height()};
    if (h.index < 0) {
      s.kind = SingularityKind::kSaddle;
    } else {
      // Mean |cos| between the field and the radial direction on a ring.
      double sum = 0;
      int n = 0;
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * kPi * k / 24;
        const double x = gx + o.ring_radius * std::cos(a), y = gy + o.ring_radius * std::sin(a);
        const int i = static_cast<int>(std::lround(x)), j = static_cast<int>(std::lround(y));
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const double fa = cell_angle(f, f.index(i, j), axial);
        sum += std::abs(std::cos(fa - a));
        ++n;
      }
      const double c = n ? sum / n : 0.5;
      s.kind = c < 0.35 ? SingularityKind::kCentre
                        : (c > 0.8 ? SingularityKind::kNode : SingularityKind::kFocus);
    }
    out.push_back(s);
  }
  return out;
}

std::vector<CirculatingRegion> find_circulating_regions(
    const std::vector<Singularity>& singularities, const FlowGrid& axial_in, const FlowGrid& stream,
    const std::vector<SkeletalStroke>& strokes, const std::vector<Vec2>& obstacle_centres,
    const Vec2& direction, const CirculationOptions& o) {
  const FlowGrid axial = gaussian_smooth(axial_in, 1.0);
  const Vec2 g = normalized(direction);
  const double cell = std::sqrt(axial.cell_width() * axial.cell_height());
  std::vector<CirculatingRegion> out;
  for (const auto& s : singularities) {
    if (s.kind == SingularityKind::kSaddle) continue;
    const bool radiant = s.kind == SingularityKind::kNode;
    const Vec2 cg = axial.to_grid(s.position);
    // Grow rings while most of each ring runs round (or, for a node, away from) the centre.
    double radius = 0;
    for (double r = 1.5; r <= o.max_radius_cells; r += 1.0) {
      int good = 0, total = 0;
      const int samples = std::max(12, static_cast<int>(2 * kPi * r));
      for (int k = 0; k < samples; ++k) {
        const double a = 2 * kPi * k / samples;
        const int i = static_cast<int>(std::lround(cg.x + r * std::cos(a)));
        const int j = static_cast<int>(std::lround(cg.y + r * std::sin(a)));
        if (i < 0 || j < 0 || i >= axial.nx || j >= axial.ny) continue;
        const std::size_t c = axial.index(i, j);
        if (axial.u[c] == 0 && axial.v[c] == 0) continue;  // solid
        ++total;
        const double fa = 0.5 * std::atan2(axial.v[c], axial.u[c]);
        const double cr = std::abs(std::cos(fa - a));
        good += radiant ? cr > 1.0 - o.tangential_cos : cr < o.tangential_cos;
      }
      if (total == 0 || good < o.ring_fraction * total) break;
      radius = r;
    }
    if (radius < o.min_radius_cells || radius * cell < o.min_radius) continue;
    CirculatingRegion reg;
    reg.centre = s.position;
    reg.radius = radius * cell;
    reg.radiant = radiant;
    // Circulating strokes: flow path mostly inside, running round the centre.
    for (const auto& st : strokes) {
      const Polyline p = st.flow_path.sample(24);
      int inside = 0;
      double tang = 0, turn = 0;
      for (std::size_t k = 0; k + 1 < p.size(); ++k) {
        const Vec2 m = 0.5 * (p[k] + p[k + 1]);
        const Vec2 rad = m - reg.centre;
        if (norm(rad) > reg.radius) continue;
        ++inside;
        const Vec2 t = normalized(p[k + 1] - p[k]);
        tang += std::abs(dot(t, normalized(rad)));
        if (k + 2 < p.size()) {
          const Vec2 t2 = normalized(p[k + 2] - p[k + 1]);
          turn += std::atan2(cross(t, t2), dot(t, t2));
        }
      }
      if (inside < o.stroke_inside * (p.size() - 1)) continue;
      // A ripple's or whirl's painted arc turns; a straight line passing by does not.
      if (!radiant && std::abs(turn) * 180.0 / M_PI < o.min_turn_deg) continue;
      const double c = tang / inside;
      if (radiant ? c > 1.0 - o.tangential_cos : c < o.tangential_cos) reg.strokes.push_back(st.id);
    }
    if (static_cast<int>(reg.strokes.size()) < o.min_strokes) continue;
    reg.spin = whirl_spin(reg, stream, obstacle_centres, g);
    out.push_back(std::move(reg));
  }
  return out;
}

std::vector<unsigned char> circulating_mask(const FlowGrid& grid,
                                            const std::vector<CirculatingRegion>& regions) {
  std::vector<unsigned char> m(grid.size(), 0);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i)
      for (const auto& r : regions)
        if (distance(grid.cell_centre(i, j), r.centre) < r.radius) m[grid.index(i, j)] = 1;
  return m;
}

}  // namespace inkflow
