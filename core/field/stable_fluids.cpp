#include "core/field/stable_fluids.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

OpenSides open_sides_for(const Vec2& direction, double min_cos) {
  const Vec2 d = normalized(direction);
  OpenSides s;
  s.left = s.right = std::abs(d.x) >= min_cos;
  s.top = s.bottom = std::abs(d.y) >= min_cos;
  return s;
}

namespace {

inline float bilerp(const float* f, int w, int h, float x, float y) {
  // Written so a NaN lands on 0 (comparisons with NaN are false).
  x = x > 0.f ? std::min(x, static_cast<float>(w - 1)) : 0.f;
  y = y > 0.f ? std::min(y, static_cast<float>(h - 1)) : 0.f;
  const int i = std::min(static_cast<int>(x), w - 2), j = std::min(static_cast<int>(y), h - 2);
  const float fx = x - i, fy = y - j;
  const float* r0 = f + static_cast<std::ptrdiff_t>(j) * w + i;
  const float* r1 = r0 + w;
  const float a = r0[0] + fx * (r0[1] - r0[0]);
  const float b = r1[0] + fx * (r1[1] - r1[0]);
  return a + fy * (b - a);
}

}  // namespace

std::optional<std::pair<std::string, std::string>> scribble_value_problem(const Scribble& s) {
  if (!(s.radius > 0 && s.radius <= 10000))
    return std::pair<std::string, std::string>{"radius", "must lie in (0, 10000] pixels"};
  if (!(std::abs(s.speed) <= 100))
    return std::pair<std::string, std::string>{"speed", "must lie in [-100, 100] pixels per frame"};
  return std::nullopt;
}

FluidSolver::FluidSolver(int nx, int ny, const Rect& region,
                         const std::vector<unsigned char>& solid, const OpenSides& open,
                         const FluidOptions& options)
    : nx_(nx),
      ny_(ny),
      region_(region),
      dx_(static_cast<double>(region.width) / nx),
      dy_(static_cast<double>(region.height) / ny),
      solid_(solid),
      open_(open),
      o_(options),
      pressure_solver_(nx, ny, dx_, dy_, solid, open, options.pressure) {
  INKFLOW_CHECK_EQ(solid.size(), static_cast<std::size_t>(nx) * ny);
  INKFLOW_CHECK(nx >= 2 && ny >= 2);
  const std::size_t nu = static_cast<std::size_t>(nx + 1) * ny,
                    nv = static_cast<std::size_t>(nx) * (ny + 1);
  u_.assign(nu, 0.f), u_tmp_.assign(nu, 0.f), drive_u_.assign(nu, 0.f), scrib_u_.assign(nu, 0.f);
  v_.assign(nv, 0.f), v_tmp_.assign(nv, 0.f), drive_v_.assign(nv, 0.f), scrib_v_.assign(nv, 0.f);
  scrib_mu_.assign(nu, 0.f), scrib_mv_.assign(nv, 0.f);
  p_.assign(static_cast<std::size_t>(nx) * ny, 0.f);
  rhs_.assign(p_.size(), 0.f);
  u_fixed_.assign(nu, 0), v_fixed_.assign(nv, 0);
  auto sol = [&](int i, int j) { return solid_[static_cast<std::size_t>(j) * nx + i] != 0; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      bool fixed;
      if (i == 0)
        fixed = !open.left || sol(0, j);
      else if (i == nx)
        fixed = !open.right || sol(nx - 1, j);
      else
        fixed = sol(i - 1, j) || sol(i, j);
      u_fixed_[static_cast<std::size_t>(j) * (nx + 1) + i] = fixed;
    }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      bool fixed;
      if (j == 0)
        fixed = !open.top || sol(i, 0);
      else if (j == ny)
        fixed = !open.bottom || sol(i, ny - 1);
      else
        fixed = sol(i, j - 1) || sol(i, j);
      v_fixed_[static_cast<std::size_t>(j) * nx + i] = fixed;
    }
  u_free_.resize(nu), v_free_.resize(nv), fluid_.resize(solid_.size());
  for (std::size_t f = 0; f < nu; ++f) u_free_[f] = u_fixed_[f] ? 0.f : 1.f;
  for (std::size_t f = 0; f < nv; ++f) v_free_[f] = v_fixed_[f] ? 0.f : 1.f;
  for (std::size_t c = 0; c < solid_.size(); ++c) fluid_[c] = solid_[c] ? 0.f : 1.f;
  u_prev_.assign(nu, 0.f), v_prev_.assign(nv, 0.f);
  row_a_.assign(nx + 2, 0.f), row_b_.assign(nx + 2, 0.f), row_slow_.assign(nx + 2, 0);
  for (auto* a : {&w_, &aw_, &fx_, &fy_}) a->assign(solid_.size(), 0.f);
}

void FluidSolver::cells_to_faces(const FlowGrid& d, std::vector<float>& fu,
                                 std::vector<float>& fv) const {
  INKFLOW_CHECK(d.nx == nx_ && d.ny == ny_);
  fu.assign(u_.size(), 0.f);
  fv.assign(v_.size(), 0.f);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i <= nx_; ++i) {
      const int a = std::max(i - 1, 0), b = std::min(i, nx_ - 1);
      fu[static_cast<std::size_t>(j) * (nx_ + 1) + i] =
          0.5f * (d.u[d.index(a, j)] + d.u[d.index(b, j)]);
    }
  for (int j = 0; j <= ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const int a = std::max(j - 1, 0), b = std::min(j, ny_ - 1);
      fv[static_cast<std::size_t>(j) * nx_ + i] = 0.5f * (d.v[d.index(i, a)] + d.v[d.index(i, b)]);
    }
}

void FluidSolver::set_drive(const FlowGrid& d) {
  cells_to_faces(d, drive_u_, drive_v_);
}

void FluidSolver::set_velocity(const FlowGrid& d) {
  const auto du = drive_u_, dv = drive_v_;
  set_drive(d);
  u_ = drive_u_, v_ = drive_v_;
  drive_u_ = du, drive_v_ = dv;
  enforce_boundaries();
}

void FluidSolver::set_scribbles(std::vector<Scribble> scribbles) {
  std::fill(scrib_u_.begin(), scrib_u_.end(), 0.f);
  std::fill(scrib_v_.begin(), scrib_v_.end(), 0.f);
  std::fill(scrib_mu_.begin(), scrib_mu_.end(), 0.f);
  std::fill(scrib_mv_.begin(), scrib_mv_.end(), 0.f);
  const double step = 0.25 * std::min(dx_, dy_);
  // Each face takes the target of the nearest scribble point within the
  // scribble's radius, weighted by 1 - distance / radius.
  auto mark = [&](std::vector<float>& target, std::vector<float>& weight, std::size_t f,
                  double value, double w) {
    if (w > weight[f]) weight[f] = static_cast<float>(w), target[f] = static_cast<float>(value);
  };
  const double diagonal = std::hypot(region_.width, region_.height);
  auto cell = [](double c, int lo, int hi) {
    return static_cast<int>(std::clamp(c, static_cast<double>(lo), static_cast<double>(hi)));
  };
  for (const auto& s : scribbles) {
    if (s.path.size() < 2 || !std::isfinite(s.speed) || !std::isfinite(s.radius)) continue;
    bool finite = true;
    for (const Vec2& p : s.path) finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
    if (!finite) continue;
    // A radius beyond the region's diagonal covers it all already.
    const double r = std::clamp(s.radius, 0.5 * std::max(dx_, dy_), diagonal);
    const double speed = std::clamp(s.speed, -max_speed(), max_speed());
    const Polyline line = resample_polyline(s.path, step);
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Vec2 t = normalized(line[k + 1] - line[k]) * speed;
      const Vec2 q = line[k];
      const int i0 = cell(std::floor((q.x - r - region_.x) / dx_), 0, nx_ + 1);
      const int i1 = cell(std::ceil((q.x + r - region_.x) / dx_), -1, nx_);
      const int j0 = cell(std::floor((q.y - r - region_.y) / dy_), 0, ny_ + 1);
      const int j1 = cell(std::ceil((q.y + r - region_.y) / dy_), -1, ny_);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          if (j < ny_) {  // u face (i, j) at (x_i, y_j+1/2)
            const double d =
                std::hypot(region_.x + i * dx_ - q.x, region_.y + (j + 0.5) * dy_ - q.y);
            if (d < r)
              mark(scrib_u_, scrib_mu_, static_cast<std::size_t>(j) * (nx_ + 1) + i, t.x,
                   1 - d / r);
          }
          if (i < nx_) {  // v face (i, j) at (x_i+1/2, y_j)
            const double d =
                std::hypot(region_.x + (i + 0.5) * dx_ - q.x, region_.y + j * dy_ - q.y);
            if (d < r)
              mark(scrib_v_, scrib_mv_, static_cast<std::size_t>(j) * nx_ + i, t.y, 1 - d / r);
          }
        }
    }
  }
}

void FluidSolver::set_force(const FlowGrid& f) {
  if (f.size() == 0) {
    force_u_.clear(), force_v_.clear();
    return;
  }
  cells_to_faces(f, force_u_, force_v_);
}

void FluidSolver::set_moving_objects(std::vector<MovingObject> objects) {
  objects_ = std::move(objects);
}

void FluidSolver::enforce_boundaries() {
  for (std::size_t f = 0; f < u_.size(); ++f) u_[f] *= u_free_[f];
  for (std::size_t f = 0; f < v_.size(); ++f) v_[f] *= v_free_[f];
}

void FluidSolver::apply_forces() {
  const float dt = static_cast<float>(o_.dt);
  const float kd = std::min(1.0f, dt * static_cast<float>(o_.drive_rate));
  const float ks = std::min(1.0f, dt * static_cast<float>(o_.scribble_rate));
  if (!force_u_.empty()) {
    for (std::size_t f = 0; f < u_.size(); ++f) u_[f] += dt * force_u_[f];
    for (std::size_t f = 0; f < v_.size(); ++f) v_[f] += dt * force_v_[f];
  }
  if (kd > 0) {
    for (std::size_t f = 0; f < u_.size(); ++f) u_[f] += kd * (drive_u_[f] - u_[f]);
    for (std::size_t f = 0; f < v_.size(); ++f) v_[f] += kd * (drive_v_[f] - v_[f]);
  }
  if (ks > 0) {
    for (std::size_t f = 0; f < u_.size(); ++f) u_[f] += ks * scrib_mu_[f] * (scrib_u_[f] - u_[f]);
    for (std::size_t f = 0; f < v_.size(); ++f) v_[f] += ks * scrib_mv_[f] * (scrib_v_[f] - v_[f]);
  }
  // Moving objects: f = S_dynamic (v_object - u), with a smooth falloff over
  // the object's radius, so the water is pushed along and parts around it.
  for (const auto& ob : objects_) {
    if (!std::isfinite(ob.centre.x) || !std::isfinite(ob.centre.y) || !std::isfinite(ob.radius) ||
        !(ob.radius > 0))
      continue;
    const double k = std::min(1.0, o_.dt * o_.dynamic_strength);
    const double r2 = ob.radius * ob.radius;
    // Cell bounds in double, clamped to the grid before the cast (a huge
    // radius or a far centre must not overflow an int).
    auto cell = [](double c, int lo, int hi) {
      return static_cast<int>(
          std::clamp(std::floor(c), static_cast<double>(lo), static_cast<double>(hi)));
    };
    const int i0 = cell((ob.centre.x - ob.radius - region_.x) / dx_ - 1, 0, nx_);
    const int i1 = cell((ob.centre.x + ob.radius - region_.x) / dx_ + 2, -1, nx_);
    const int j0 = cell((ob.centre.y - ob.radius - region_.y) / dy_ - 1, 0, ny_);
    const int j1 = cell((ob.centre.y + ob.radius - region_.y) / dy_ + 2, -1, ny_);
    const Vec2 ov = limited(ob.velocity);
    for (int j = j0; j < std::min(j1, ny_); ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec2 p{region_.x + i * dx_, region_.y + (j + 0.5) * dy_};
        const double d2 =
            (p.x - ob.centre.x) * (p.x - ob.centre.x) + (p.y - ob.centre.y) * (p.y - ob.centre.y);
        if (d2 >= r2) continue;
        const double w = k * (1.0 - d2 / r2);
        float& u = u_[static_cast<std::size_t>(j) * (nx_ + 1) + i];
        u += static_cast<float>(w * (ov.x - u));
      }
    for (int j = j0; j <= std::min(j1, ny_); ++j)
      for (int i = i0; i < std::min(i1, nx_); ++i) {
        const Vec2 p{region_.x + (i + 0.5) * dx_, region_.y + j * dy_};
        const double d2 =
            (p.x - ob.centre.x) * (p.x - ob.centre.x) + (p.y - ob.centre.y) * (p.y - ob.centre.y);
        if (d2 >= r2) continue;
        const double w = k * (1.0 - d2 / r2);
        float& v = v_[static_cast<std::size_t>(j) * nx_ + i];
        v += static_cast<float>(w * (ov.y - v));
      }
  }
}

void FluidSolver::confine_vorticity() {
  if (o_.vorticity_epsilon <= 0) return;
  const int nx = nx_, ny = ny_;
  const std::size_t su = nx + 1;
  // Cell-centred velocity (fx_, fy_ reused), then vorticity w and |w|.
  float* __restrict uc = fx_.data();
  float* __restrict vc = fy_.data();
  for (int j = 0; j < ny; ++j) {
    const float* u = u_.data() + j * su;
    const float* v0 = v_.data() + static_cast<std::size_t>(j) * nx;
    const float* v1 = v0 + nx;
    float* ou = uc + static_cast<std::size_t>(j) * nx;
    float* ov = vc + static_cast<std::size_t>(j) * nx;
    for (int i = 0; i < nx; ++i) {
      ou[i] = 0.5f * (u[i] + u[i + 1]);
      ov[i] = 0.5f * (v0[i] + v1[i]);
    }
  }
  const float hx = static_cast<float>(0.5 / dx_), hy = static_cast<float>(0.5 / dy_);
  float* __restrict w = w_.data();
  float* __restrict aw = aw_.data();
  for (int j = 1; j + 1 < ny; ++j) {
    const std::size_t r = static_cast<std::size_t>(j) * nx;
    for (int i = 1; i + 1 < nx; ++i) {
      const std::size_t c = r + i;
      const float curl = (vc[c + 1] - vc[c - 1]) * hx - (uc[c + nx] - uc[c - nx]) * hy;
      w[c] = curl;
      aw[c] = std::abs(curl);
    }
  }
  // f = eps h (N x omega z) = eps h omega (N_y, -N_x), N = grad|w| / |grad|w||,
  // added to the faces as the mean of the two cells beside each face.
  const float eps = static_cast<float>(o_.vorticity_epsilon * std::sqrt(dx_ * dy_) * o_.dt);
  float* __restrict fx = fx_.data();
  float* __restrict fy = fy_.data();
  const float* __restrict fl = fluid_.data();
  std::fill(fx_.begin(), fx_.end(), 0.f);
  std::fill(fy_.begin(), fy_.end(), 0.f);
  for (int j = 2; j + 2 < ny; ++j) {
    const std::size_t r = static_cast<std::size_t>(j) * nx;
    for (int i = 2; i + 2 < nx; ++i) {
      const std::size_t c = r + i;
      const float gx = (aw[c + 1] - aw[c - 1]) * hx, gy = (aw[c + nx] - aw[c - nx]) * hy;
      const float k = eps * w[c] * fl[c] / (std::sqrt(gx * gx + gy * gy) + 1e-12f);
      fx[c] = k * gy;
      fy[c] = -k * gx;
    }
  }
  for (int j = 0; j < ny; ++j) {
    float* u = u_.data() + j * su;
    const float* f = fx + static_cast<std::size_t>(j) * nx;
    for (int i = 1; i < nx; ++i) u[i] += 0.5f * (f[i - 1] + f[i]);
  }
  for (int j = 1; j < ny; ++j) {
    float* v = v_.data() + static_cast<std::size_t>(j) * nx;
    const float* f0 = fy + static_cast<std::size_t>(j - 1) * nx;
    const float* f1 = f0 + nx;
    for (int i = 0; i < nx; ++i) v[i] += 0.5f * (f0[i] + f1[i]);
  }
}

namespace {

/// Semi-Lagrangian sample of one interior row of a face grid f (w x h, row j):
/// out[i] = f at (i - a[i], j - b[i]) for i in [1, w - 2], where every
/// displacement is below one cell, so the bilinear footprint is the face and
/// its neighbours on the upwind sides. Branch-free, so the compiler vectorises
/// it. Faces that move a cell or more are left for the caller (they are
/// computed here with the step cut to one cell).
/// Writes the indices of the faces that move a cell or more into slow and
/// returns their count.
int advect_row_small_steps(const float* __restrict f, int w, int j, const float* __restrict a,
                           const float* __restrict b, float* __restrict out, int* __restrict slow) {
  const float* r0 = f + static_cast<std::ptrdiff_t>(j) * w;
  const float* rm = r0 - w;
  const float* rp = r0 + w;
  int n = 0;
  for (int i = 1; i < w - 1; ++i) {
    slow[n] = i;
    n += !(std::abs(a[i]) < 1.f && std::abs(b[i]) < 1.f);
  }
  for (int i = 1; i < w - 1; ++i) {
    // Upwind selections as arithmetic blends (both neighbours are loaded), so
    // the loop has no conditional loads and vectorises.
    const float ma = a[i] > 0 ? 1.f : 0.f, mb = b[i] > 0 ? 1.f : 0.f;
    const float fx = std::min(std::abs(a[i]), 1.f), fy = std::min(std::abs(b[i]), 1.f);
    const float f00 = r0[i];
    const float f10 = r0[i + 1] + ma * (r0[i - 1] - r0[i + 1]);
    const float ym = rm[i + 1] + ma * (rm[i - 1] - rm[i + 1]);
    const float yp = rp[i + 1] + ma * (rp[i - 1] - rp[i + 1]);
    const float f01 = rp[i] + mb * (rm[i] - rp[i]);
    const float f11 = yp + mb * (ym - yp);
    const float top = f00 + fx * (f10 - f00);
    const float bot = f01 + fx * (f11 - f01);
    out[i] = top + fy * (bot - top);
  }
  return n;
}

}  // namespace

void FluidSolver::advect(bool scalar_only) {
  // Grids are at least 2 x 2 cells (checked in the constructor), so bilerp's
  // 2 x 2 footprints fit.
  const int nx = nx_, ny = ny_;
  const float sx = static_cast<float>(o_.dt / dx_), sy = static_cast<float>(o_.dt / dy_);
  const float* U = u_.data();
  const float* V = v_.data();
  const int su = nx + 1;
  float* __restrict a = row_a_.data();
  float* __restrict b = row_b_.data();
  int* __restrict slow = row_slow_.data();
  // u faces: position (i, j + 0.5) in cell units; u-grid index space = (x, y - 0.5).
  for (int j = 0; j < ny; ++j) {
    const float* v0 = V + static_cast<std::size_t>(j) * nx;
    const float* v1 = v0 + nx;
    float* out = u_tmp_.data() + static_cast<std::size_t>(j) * su;
    const float* urow = U + static_cast<std::size_t>(j) * su;
    for (int i = 1; i < nx; ++i) {
      a[i] = urow[i] * sx;
      b[i] = 0.25f * (v0[i - 1] + v0[i] + v1[i - 1] + v1[i]) * sy;
    }
    auto scalar = [&](int i) {
      const int ia = i > 0 ? i - 1 : 0, ib = i < nx ? i : nx - 1;
      const float vf = 0.25f * (v0[ia] + v0[ib] + v1[ia] + v1[ib]);
      out[i] = bilerp(U, su, ny, i - urow[i] * sx, j - vf * sy);
    };
    if (!scalar_only && j > 0 && j + 1 < ny) {
      const int n = advect_row_small_steps(U, su, j, a, b, out, slow);
      for (int k = 0; k < n; ++k) scalar(slow[k]);
      scalar(0);
      scalar(nx);
    } else {
      for (int i = 0; i <= nx; ++i) scalar(i);
    }
  }
  // v faces: position (i + 0.5, j); v-grid index space = (x - 0.5, y).
  for (int j = 0; j <= ny; ++j) {
    const float* ua = U + static_cast<std::size_t>(j > 0 ? j - 1 : 0) * su;
    const float* ub = U + static_cast<std::size_t>(j < ny ? j : ny - 1) * su;
    float* out = v_tmp_.data() + static_cast<std::size_t>(j) * nx;
    const float* vrow = V + static_cast<std::size_t>(j) * nx;
    for (int i = 1; i + 1 < nx; ++i) {
      a[i] = 0.25f * (ua[i] + ua[i + 1] + ub[i] + ub[i + 1]) * sx;
      b[i] = vrow[i] * sy;
    }
    auto scalar = [&](int i) {
      const float uf = 0.25f * (ua[i] + ua[i + 1] + ub[i] + ub[i + 1]);
      out[i] = bilerp(V, nx, ny + 1, i - uf * sx, j - vrow[i] * sy);
    };
    if (!scalar_only && j > 0 && j < ny) {
      const int n = advect_row_small_steps(V, nx, j, a, b, out, slow);
      for (int k = 0; k < n; ++k) scalar(slow[k]);
      scalar(0);
      scalar(nx - 1);
    } else {
      for (int i = 0; i < nx; ++i) scalar(i);
    }
  }
  u_.swap(u_tmp_);
  v_.swap(v_tmp_);
}

void FluidSolver::diffuse() {
  if (o_.viscosity <= 0 || o_.diffusion_sweeps <= 0) return;
  // Implicit diffusion (I - nu dt L) u_new = u by Jacobi sweeps, per component.
  const float ax = static_cast<float>(o_.viscosity * o_.dt / (dx_ * dx_));
  const float ay = static_cast<float>(o_.viscosity * o_.dt / (dy_ * dy_));
  auto sweep = [&](std::vector<float>& f, std::vector<float>& t, const std::vector<float>& f0,
                   int w, int h) {
    for (int k = 0; k < o_.diffusion_sweeps; ++k) {
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          const std::size_t c = static_cast<std::size_t>(j) * w + i;
          float s = f0[c], d = 1.f;
          if (i > 0) s += ax * f[c - 1], d += ax;
          if (i + 1 < w) s += ax * f[c + 1], d += ax;
          if (j > 0) s += ay * f[c - w], d += ay;
          if (j + 1 < h) s += ay * f[c + w], d += ay;
          t[c] = s / d;
        }
      f.swap(t);
    }
  };
  const auto u0 = u_, v0 = v_;
  sweep(u_, u_tmp_, u0, nx_ + 1, ny_);
  sweep(v_, v_tmp_, v0, nx_, ny_ + 1);
}

void FluidSolver::divergence_into(std::vector<float>& d, float scale) const {
  const float ix = static_cast<float>(scale / dx_), iy = static_cast<float>(scale / dy_);
  const int nx = nx_;
  for (int j = 0; j < ny_; ++j) {
    const float* u = u_.data() + static_cast<std::size_t>(j) * (nx + 1);
    const float* v0 = v_.data() + static_cast<std::size_t>(j) * nx;
    const float* v1 = v0 + nx;
    const float* fl = fluid_.data() + static_cast<std::size_t>(j) * nx;
    float* o = d.data() + static_cast<std::size_t>(j) * nx;
    for (int i = 0; i < nx; ++i) o[i] = ((u[i + 1] - u[i]) * ix + (v1[i] - v0[i]) * iy) * fl[i];
  }
}

std::vector<float> FluidSolver::divergence() const {
  std::vector<float> d(static_cast<std::size_t>(nx_) * ny_, 0.f);
  divergence_into(d, 1.f);
  return d;
}

PressureSolveReport FluidSolver::project() {
  enforce_boundaries();
  divergence_into(rhs_, -1.f);
  last_projection_ = pressure_solver_.solve(rhs_, p_);
  const int nx = nx_, ny = ny_;
  const float ix = static_cast<float>(1.0 / dx_), iy = static_cast<float>(1.0 / dy_);
  for (int j = 0; j < ny; ++j) {
    float* u = u_.data() + static_cast<std::size_t>(j) * (nx + 1);
    const float* fr = u_free_.data() + static_cast<std::size_t>(j) * (nx + 1);
    const float* p = p_.data() + static_cast<std::size_t>(j) * nx;
    u[0] -= p[0] * ix * fr[0];
    for (int i = 1; i < nx; ++i) u[i] -= (p[i] - p[i - 1]) * ix * fr[i];
    u[nx] -= -p[nx - 1] * ix * fr[nx];
  }
  for (int j = 0; j <= ny; ++j) {
    float* v = v_.data() + static_cast<std::size_t>(j) * nx;
    const float* fr = v_free_.data() + static_cast<std::size_t>(j) * nx;
    const float* pt = j > 0 ? p_.data() + static_cast<std::size_t>(j - 1) * nx : nullptr;
    const float* pb = j < ny ? p_.data() + static_cast<std::size_t>(j) * nx : nullptr;
    if (pt && pb) {
      for (int i = 0; i < nx; ++i) v[i] -= (pb[i] - pt[i]) * iy * fr[i];
    } else if (pb) {
      for (int i = 0; i < nx; ++i) v[i] -= pb[i] * iy * fr[i];
    } else {
      for (int i = 0; i < nx; ++i) v[i] -= -pt[i] * iy * fr[i];
    }
  }
  return last_projection_;
}

void FluidSolver::clear_scratch() {
  for (auto* a :
       {&u_tmp_, &v_tmp_, &rhs_, &u_prev_, &v_prev_, &w_, &aw_, &fx_, &fy_, &row_a_, &row_b_})
    std::fill(a->begin(), a->end(), 0.f);
  std::fill(row_slow_.begin(), row_slow_.end(), 0);
  pressure_solver_.clear_work();
}

double FluidSolver::max_speed() const {
  return o_.max_cfl * std::min(dx_, dy_) / o_.dt;
}

Vec2 FluidSolver::limited(const Vec2& v) const {
  const double m = max_speed();
  auto one = [m](double x) { return std::isfinite(x) ? std::clamp(x, -m, m) : 0.0; };
  return {one(v.x), one(v.y)};
}

void FluidSolver::limit_velocity() {
  const float m = static_cast<float>(max_speed());
  for (auto* f : {&u_, &v_})
    for (float& x : *f) x = std::isfinite(x) ? std::clamp(x, -m, m) : 0.f;
}

void FluidSolver::step() {
  apply_forces();
  confine_vorticity();
  limit_velocity();
  enforce_boundaries();
  advect();
  diffuse();
  project();
}

int FluidSolver::run_to_steady_state(double tolerance, int max_steps, ProgressSink& progress) {
  int s = 0;
  for (; s < max_steps; ++s) {
    std::copy(u_.begin(), u_.end(), u_prev_.begin());
    std::copy(v_.begin(), v_.end(), v_prev_.begin());
    step();
    float change = 0;
    for (std::size_t f = 0; f < u_.size(); ++f)
      change = std::max(change, std::abs(u_[f] - u_prev_[f]));
    for (std::size_t f = 0; f < v_.size(); ++f)
      change = std::max(change, std::abs(v_[f] - v_prev_[f]));
    last_change_ = change;
    if ((s & 15) == 0) progress.report("navier-stokes", static_cast<double>(s) / max_steps);
    if (last_change_ < tolerance) {
      ++s;
      break;
    }
  }
  progress.report("navier-stokes", 1.0);
  return s;
}

FlowGrid FluidSolver::velocity() const {
  FlowGrid g(nx_, ny_, region_);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
      if (solid_[c]) continue;
      g.u[c] = 0.5f * (u_[j * (nx_ + 1) + i] + u_[j * (nx_ + 1) + i + 1]);
      g.v[c] = 0.5f * (v_[c] + v_[static_cast<std::size_t>(j + 1) * nx_ + i]);
    }
  return g;
}

}  // namespace inkflow
