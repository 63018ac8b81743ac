#include "core/field/initial_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

std::string to_string(StrokeRelation r) {
  return r == StrokeRelation::kParallel ? "parallel" : "perpendicular";
}

StrokeRelation parse_relation(const std::string& text, const std::string& source) {
  if (text == "parallel") return StrokeRelation::kParallel;
  if (text == "perpendicular") return StrokeRelation::kPerpendicular;
  throw InputError(source, "must be parallel or perpendicular, not '" + text + "'");
}

namespace {

/// Mean of the 8-neighbours of cell (i, j) for which use(k) holds; false when none does.
template <class Use>
bool neighbour_mean(const FlowGrid& f, int i, int j, Use use, float& u, float& v) {
  double su = 0, sv = 0;
  int n = 0;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int a = i + di, b = j + dj;
      if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= f.nx || b >= f.ny) continue;
      const std::size_t k = static_cast<std::size_t>(b) * f.nx + a;
      if (!use(k)) continue;
      su += f.u[k], sv += f.v[k], ++n;
    }
  if (n == 0) return false;
  u = static_cast<float>(su / n), v = static_cast<float>(sv / n);
  return true;
}

}  // namespace

void propagate_fill(FlowGrid& f, std::vector<unsigned char> known,
                    const std::vector<unsigned char>& solid, int max_iterations) {
  INKFLOW_CHECK_EQ(known.size(), f.size());
  auto is_solid = [&](std::size_t c) { return !solid.empty() && solid[c]; };
  auto is_known = [&](std::size_t k) { return known[k] != 0; };
  std::vector<std::size_t> front;
  std::vector<float> nu, nv;
  for (int it = 0; it < max_iterations; ++it) {
    front.clear(), nu.clear(), nv.clear();
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * f.nx + i;
        float u = 0, v = 0;
        if (known[c] || is_solid(c) || !neighbour_mean(f, i, j, is_known, u, v)) continue;
        front.push_back(c), nu.push_back(u), nv.push_back(v);
      }
    if (front.empty()) break;
    for (std::size_t k = 0; k < front.size(); ++k) {
      f.u[front[k]] = nu[k], f.v[front[k]] = nv[k];
      known[front[k]] = 1;
    }
  }
}

void relax_fill(FlowGrid& f, const std::vector<unsigned char>& fixed,
                const std::vector<unsigned char>& solid, int sweeps) {
  auto fluid = [&](std::size_t k) { return solid.empty() || !solid[k]; };
  for (int it = 0; it < sweeps; ++it)
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * f.nx + i;
        if (fixed[c] || !fluid(c)) continue;
        neighbour_mean(f, i, j, fluid, f.u[c], f.v[c]);
      }
}

InitialField build_initial_field(const std::vector<SkeletalStroke>& strokes, int nx, int ny,
                                 const Rect& region, const std::vector<unsigned char>& solid_in,
                                 const Vec2& direction, StrokeRelation relation,
                                 const InitialFieldOptions& o) {
  INKFLOW_CHECK(nx > 0 && ny > 0);
  INKFLOW_CHECK(norm(direction) > 0);
  const std::vector<unsigned char> solid =
      solid_in.empty() ? std::vector<unsigned char>(static_cast<std::size_t>(nx) * ny, 0)
                       : solid_in;
  INKFLOW_CHECK_EQ(solid.size(), static_cast<std::size_t>(nx) * ny);
  const Vec2 g = normalized(direction);
  InitialField out;
  out.field = FlowGrid(nx, ny, region);
  out.axial = FlowGrid(nx, ny, region);
  const std::size_t n = out.field.size();
  out.known.assign(n, 0);
  out.samples.assign(n, 0.f);
  // Per-cell accumulators: oriented direction, axial direction, oscillation.
  std::vector<double> su(n, 0), sv(n, 0), au(n, 0), av(n, 0), osc(n, 0);
  const double cell = std::min(out.field.cell_width(), out.field.cell_height());
  for (const auto& s : strokes) {
    if (s.flow_path.control_points.size() < 2) continue;
    int ns = o.samples_per_stroke;
    if (ns <= 0) ns = std::max(4, static_cast<int>(std::ceil(s.length / cell)) + 1);
    // Directions are chords over one oscillation wavelength (half each side),
    // so a wavy stroke gives the direction it travels, not its wiggles.
    const Polyline dense = resample_polyline(s.flow_path.sample(std::max(8, 4 * ns)), 1.0);
    const std::vector<double> arc = cumulative_arc_length(dense);
    const double total = arc.back();
    const double half_wave =
        s.oscillation.frequency > 0 ? std::min(0.5 / s.oscillation.frequency, 0.5 * total) : 0.0;
    const double h = std::max({cell, half_wave, o.chord_fraction * total});
    auto at = [&](double t) {
      t = std::clamp(t, 0.0, total);
      const auto it = std::lower_bound(arc.begin(), arc.end(), t);
      const std::size_t k = std::min<std::size_t>(it - arc.begin(), dense.size() - 1);
      return dense[k];
    };
    Polyline pts(ns + 1);
    for (int k = 0; k <= ns; ++k) pts[k] = at(total * k / ns);
    Polyline dirs;
    double along = 0;
    for (int k = 0; k < ns; ++k) {
      const double t = total * (k + 0.5) / ns;
      Vec2 d = at(t + h) - at(t - h);
      if (norm(d) < 1e-9) d = pts[k + 1] - pts[k];
      Vec2 tn = normalized(d);
      if (relation == StrokeRelation::kPerpendicular) tn = perp(tn);
      dirs.push_back(tn);
      along += dot(tn, g);
    }
    const double sign = along >= 0 ? 1.0 : -1.0;
    const double weight = std::max(0.05, s.ink_density);
    const double osc_rel = s.oscillation.magnitude / std::max(1.0, s.mean_width);
    // Each sample is splatted onto the cells within splat_radius with a
    // Gaussian weight, so a cell's value is the weighted mean of the samples
    // near it rather than of the one sample that happens to fall in it.
    const int sr = std::max(0, static_cast<int>(std::ceil(o.splat_radius)));
    const double sig2 = std::max(0.25, 0.25 * o.splat_radius * o.splat_radius);
    for (int k = 0; k < ns; ++k) {
      const Vec2 mid = 0.5 * (pts[k] + pts[k + 1]);
      const Vec2 q = out.field.to_grid(mid);
      const int ci = static_cast<int>(std::lround(q.x)), cj = static_cast<int>(std::lround(q.y));
      const Vec2 t = dirs[k] * sign;
      const double a = std::atan2(t.y, t.x);
      const double c2 = std::cos(2 * a), s2 = std::sin(2 * a);
      for (int j = cj - sr; j <= cj + sr; ++j)
        for (int i = ci - sr; i <= ci + sr; ++i) {
          if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
          const double d2 = (i - q.x) * (i - q.x) + (j - q.y) * (j - q.y);
          if (d2 > (o.splat_radius + 0.5) * (o.splat_radius + 0.5)) continue;
          const std::size_t c = static_cast<std::size_t>(j) * nx + i;
          if (solid[c]) continue;
          const double w = weight * std::exp(-0.5 * d2 / sig2);
          su[c] += w * t.x, sv[c] += w * t.y;
          au[c] += w * c2, av[c] += w * s2;
          osc[c] += w * osc_rel;
          out.samples[c] += static_cast<float>(w);
        }
    }
  }
  for (std::size_t c = 0; c < n; ++c) out.known[c] = out.samples[c] > o.known_weight;
  // Statistics over the N_cell circle.
  const int r = std::max(1, static_cast<int>(std::ceil(o.circle_radius)));
  std::vector<double> dens(n, 0), var(n, 0), mosc(n, 0);
  double mean_d = 0, mean_v = 0, mean_o = 0;
  int known_count = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx + i;
      if (!out.known[c]) continue;
      double w = 0, ax = 0, ay = 0, os = 0;
      int cells = 0;
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di) {
          if (di * di + dj * dj > o.circle_radius * o.circle_radius) continue;
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const std::size_t k = static_cast<std::size_t>(b) * nx + a;
          ++cells;
          w += out.samples[k], ax += au[k], ay += av[k], os += osc[k];
        }
      dens[c] = w / std::max(1, cells);
      var[c] = w > 0 ? 1.0 - std::hypot(ax, ay) / w : 0.0;
      mosc[c] = w > 0 ? os / w : 0.0;
      mean_d += dens[c], mean_v += var[c], mean_o += mosc[c];
      ++known_count;
    }
  if (known_count > 0) {
    mean_d /= known_count, mean_v /= known_count, mean_o /= known_count;
    std::vector<double> raw(n, 0);
    double mean_raw = 0;
    for (std::size_t c = 0; c < n; ++c) {
      if (!out.known[c]) continue;
      const double d = mean_d > 0 ? dens[c] / mean_d : 1.0;
      const double v = mean_v > 0 ? var[c] / mean_v : 0.0;
      const double m = mean_o > 0 ? mosc[c] / mean_o : 0.0;
      raw[c] = d * (1.0 + v) * (1.0 + m);
      mean_raw += raw[c];
    }
    mean_raw /= known_count;
    for (std::size_t c = 0; c < n; ++c) {
      if (!out.known[c]) continue;
      const double strength = o.strength_scale * std::clamp(mean_raw > 0 ? raw[c] / mean_raw : 1.0,
                                                            o.min_strength, o.max_strength);
      const double len = std::hypot(su[c], sv[c]);
      Vec2 dir = len > 1e-9 ? Vec2(su[c] / len, sv[c] / len) : g;
      out.field.u[c] = static_cast<float>(dir.x * strength);
      out.field.v[c] = static_cast<float>(dir.y * strength);
      const double al = std::hypot(au[c], av[c]);
      out.axial.u[c] = static_cast<float>(al > 1e-9 ? au[c] / al : 1.0);
      out.axial.v[c] = static_cast<float>(al > 1e-9 ? av[c] / al : 0.0);
    }
    propagate_fill(out.field, out.known, solid, o.max_fill_iterations);
    propagate_fill(out.axial, out.known, solid, o.max_fill_iterations);
    if (o.fill_at_s_field)  // open water at the field's mean speed, not the fringe's
      for (std::size_t c = 0; c < n; ++c) {
        if (out.known[c] || (!solid.empty() && solid[c])) continue;
        const double m = std::hypot(out.field.u[c], out.field.v[c]);
        if (m <= 1e-9) continue;
        out.field.u[c] = static_cast<float>(out.field.u[c] / m * o.strength_scale);
        out.field.v[c] = static_cast<float>(out.field.v[c] / m * o.strength_scale);
      }
    relax_fill(out.field, out.known, solid, o.relax_sweeps);
    relax_fill(out.axial, out.known, solid, o.relax_sweeps);
  } else {
    // No strokes: the global direction everywhere.
    const double a = std::atan2(g.y, g.x);
    for (std::size_t c = 0; c < n; ++c) {
      if (solid[c]) continue;
      out.field.u[c] = static_cast<float>(g.x * o.strength_scale);
      out.field.v[c] = static_cast<float>(g.y * o.strength_scale);
      out.axial.u[c] = static_cast<float>(std::cos(2 * a));
      out.axial.v[c] = static_cast<float>(std::sin(2 * a));
    }
  }
  return out;
}

}  // namespace inkflow
