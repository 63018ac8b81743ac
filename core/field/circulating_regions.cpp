#include "core/field/circulating_regions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace inkflow {

int stream_side_spin(const CirculatingRegion& reg, const FlowGrid& stream,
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
      const int samples = std::max(12, static_cast<int>(2 * std::numbers::pi * r));
      for (int k = 0; k < samples; ++k) {
        const double a = 2 * std::numbers::pi * k / samples;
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
    reg.spin = stream_side_spin(reg, stream, obstacle_centres, g);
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
