#include "core/field/harmonic_whirl.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/field/initial_field.h"
#include "core/field/stable_fluids.h"

namespace inkflow {

std::vector<double> solve_harmonic(int nx, int ny, double dx, double dy,
                                   const std::vector<unsigned char>& fixed,
                                   const std::vector<double>& value) {
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  INKFLOW_CHECK_EQ(fixed.size(), n);
  INKFLOW_CHECK_EQ(value.size(), n);
  std::vector<int> unknown(n, -1);
  int m = 0;
  for (std::size_t c = 0; c < n; ++c)
    if (!fixed[c]) unknown[c] = m++;
  std::vector<double> out(value);
  for (std::size_t c = 0; c < n; ++c)
    if (!fixed[c]) out[c] = 0;
  if (m == 0) return out;
  const double kx = 1.0 / (dx * dx), ky = 1.0 / (dy * dy);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(m) * 5);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx + i;
      const int r = unknown[c];
      if (r < 0) continue;
      double diag = 0;
      const int ni[4] = {i - 1, i + 1, i, i};
      const int nj[4] = {j, j, j - 1, j + 1};
      for (int k = 0; k < 4; ++k) {
        const double kk = k < 2 ? kx : ky;
        diag += kk;
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= nx || nj[k] >= ny) continue;  // fixed at 0
        const std::size_t q = static_cast<std::size_t>(nj[k]) * nx + ni[k];
        if (unknown[q] >= 0) {
          t.emplace_back(r, unknown[q], -kk);
        } else {
          b[r] += kk * value[q];
        }
      }
      t.emplace_back(r, r, diag);
    }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  INKFLOW_CHECK(solver.info() == Eigen::Success);
  const Eigen::VectorXd x = solver.solve(b);
  for (std::size_t c = 0; c < n; ++c)
    if (unknown[c] >= 0) out[c] = x[unknown[c]];
  return out;
}

std::vector<double> region_omega(const FlowGrid& g, const CirculatingRegion& reg,
                                 const std::vector<unsigned char>& solid, double centre_radius) {
  const std::size_t n = g.size();
  std::vector<unsigned char> fixed(n, 1);
  std::vector<double> value(n, 0.0);
  const Vec2 cg = g.to_grid(reg.centre);
  bool any_centre = false;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      if (!solid.empty() && solid[c]) continue;
      if (distance(g.cell_centre(i, j), reg.centre) >= reg.radius) continue;
      if (std::hypot(i - cg.x, j - cg.y) <= centre_radius) {
        value[c] = 1.0;  // the central singularity
        any_centre = true;
      } else {
        fixed[c] = 0;
      }
    }
  if (!any_centre) {
    const int i = std::clamp(static_cast<int>(std::lround(cg.x)), 0, g.nx - 1);
    const int j = std::clamp(static_cast<int>(std::lround(cg.y)), 0, g.ny - 1);
    fixed[g.index(i, j)] = 1;
    value[g.index(i, j)] = 1.0;
  }
  return solve_harmonic(g.nx, g.ny, g.cell_width(), g.cell_height(), fixed, value);
}

void synthesize_circulating_field(FlowGrid& f, const std::vector<CirculatingRegion>& regions,
                                  const std::vector<unsigned char>& solid, const WhirlOptions& o) {
  const double dx = f.cell_width(), dy = f.cell_height();
  if (regions.empty()) return;
  // The stream through each region: the field round it interpolated inwards
  // (the strokes inside draw the whirl, not the stream).
  {
    const std::vector<unsigned char> inside = circulating_mask(f, regions);
    std::vector<unsigned char> outside(inside.size());
    for (std::size_t c = 0; c < inside.size(); ++c) outside[c] = !inside[c];
    propagate_fill(f, outside, solid, f.nx + f.ny);
    relax_fill(f, outside, solid, o.stream_sweeps);
    if (o.project_stream) {
      // Every side open: the projection only removes the flow into the
      // obstacles and the divergence the interpolation left; the cells
      // outside the regions keep the field as it was.
      const OpenSides open{true, true, true, true};
      FluidSolver fluid(f.nx, f.ny, f.region,
                        solid.empty() ? std::vector<unsigned char>(f.size(), 0) : solid, open);
      fluid.set_velocity(f);
      fluid.project();
      const FlowGrid projected = fluid.velocity();
      for (std::size_t c = 0; c < inside.size(); ++c)
        if (inside[c] && (solid.empty() || !solid[c]))
          f.u[c] = projected.u[c], f.v[c] = projected.v[c];
    }
  }
  for (const auto& reg : regions) {
    const std::vector<double> w = region_omega(f, reg, solid, o.centre_radius);
    // Stream speed on a ring just outside the region.
    double ring = 0;
    int rn = 0;
    for (int k = 0; k < 48; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / 48;
      const Vec2 p = reg.centre + Vec2(std::cos(a), std::sin(a)) * (reg.radius * 1.15);
      if (!f.region.contains(p)) continue;
      ring += norm(f.sample(p)), ++rn;
    }
    const double speed = (reg.placed ? o.placed_speed : o.speed) * (rn ? ring / rn : 1.0);
    // Gradient of omega (central differences, pixels) and its mean magnitude.
    std::vector<Vec2> grad(f.size(), Vec2(0, 0));
    double mean_g = 0;
    int gn = 0;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = f.index(i, j);
        if (w[c] <= 0 || w[c] >= 1) continue;
        const double wl = i > 0 ? w[c - 1] : 0, wr = i + 1 < f.nx ? w[c + 1] : 0;
        const double wt = j > 0 ? w[c - f.nx] : 0, wb = j + 1 < f.ny ? w[c + f.nx] : 0;
        grad[c] = {(wr - wl) / (2 * dx), (wb - wt) / (2 * dy)};
        mean_g += norm(grad[c]), ++gn;
      }
    if (gn == 0) continue;
    mean_g /= gn;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = f.index(i, j);
        if (!solid.empty() && solid[c]) continue;
        if (w[c] <= 0) continue;
        Vec2 dir;
        double mag = mean_g;
        if (w[c] >= 1) {
          // The centre itself: the whirl has no direction there.
          dir = Vec2(0, 0);
        } else {
          mag = norm(grad[c]);
          if (mag <= 0) continue;
          const Vec2 out_dir = -grad[c] / mag;  // omega falls outward
          dir = reg.radiant ? out_dir : perp(out_dir) * static_cast<double>(reg.spin);
        }
        const double profile = std::clamp(mag / mean_g, o.min_profile, o.max_profile);
        const Vec2 W = dir * (speed * profile);
        const double t = std::clamp(w[c] / std::max(1e-9, o.blend), 0.0, 1.0);
        const double b = t * t * (3 - 2 * t);
        // The whirl rides on the stream: added with the smooth falloff b; the
        // stream fades out only near the centre (mix), where the whirl rules.
        const double mix = std::clamp((w[c] - o.blend) / std::max(1e-9, 1 - o.blend), 0.0, 1.0);
        f.set(i, j, f.at(i, j) * (1 - mix) + W * b);
      }
    // Beyond the whirl's own ring an eddy's velocity decays like 1/r and turns
    // the water round it (the lee between a rock and its whirl): where the
    // blend weight b falls below 1, a point vortex continues the whirl's
    // speed at the ring r_b (where omega = blend), faded out by far_reach.
    if (reg.radiant || o.far_reach < 1) continue;
    double rb = 0;
    int rbn = 0;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = f.index(i, j);
        if (w[c] > 0 && std::abs(w[c] - o.blend) < 0.05)
          rb += distance(f.cell_centre(i, j), reg.centre), ++rbn;
      }
    if (rbn == 0) continue;
    rb /= rbn;
    const double reach = o.far_reach * reg.radius;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        const std::size_t c = f.index(i, j);
        if (!solid.empty() && solid[c]) continue;
        const Vec2 d = f.cell_centre(i, j) - reg.centre;
        const double r = norm(d);
        if (r < rb || r >= std::max(reach, reg.radius)) continue;
        const double t = std::clamp(w[c] / std::max(1e-9, o.blend), 0.0, 1.0);
        const double b = t * t * (3 - 2 * t);
        const double u = reach > reg.radius
                             ? std::clamp((r - reg.radius) / (reach - reg.radius), 0.0, 1.0)
                             : (r < reg.radius ? 0.0 : 1.0);
        const double taper = 1 - u * u * (3 - 2 * u);
        const Vec2 V = perp(d / r) * (reg.spin * speed * rb / r * (1 - b) * taper);
        f.set(i, j, f.at(i, j) + V);
      }
  }
}

}  // namespace inkflow
