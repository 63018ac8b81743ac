#include "core/field/pressure_multigrid.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {

/// sum a[i] * b[i] with 8 independent float lanes (vectorisable without
/// reassociation flags), flushed to double every 1024 elements.
double dot8(const float* __restrict a, const float* __restrict b, std::size_t n) {
  double total = 0;
  std::size_t i = 0;
  while (i < n) {
    const std::size_t end = std::min(n, i + 1024);
    float lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (; i + 8 <= end; i += 8)
      for (int k = 0; k < 8; ++k) lane[k] += a[i + k] * b[i + k];
    for (; i < end; ++i) lane[0] += a[i] * b[i];
    for (float l : lane) total += l;
  }
  return total;
}

}  // namespace

/// One grid of the hierarchy, stored with a one-cell ghost border (all
/// coefficients 0 there) so the stencil loops need no bounds checks.
struct PressureMultigrid::Level {
  int nx = 0, ny = 0, stride = 0;
  std::vector<float> cw, ce, cn, cs;  ///< off-diagonal couplings (0 to solids, walls, ghosts)
  std::vector<float> diag, inv_diag;  ///< inv_diag 0 in solid and ghost cells
  mutable std::vector<float> x, b, r, tmp;

  Level(int nx_, int ny_) : nx(nx_), ny(ny_), stride(nx_ + 2) {
    const std::size_t n = static_cast<std::size_t>(nx + 2) * (ny + 2);
    for (auto* v : {&cw, &ce, &cn, &cs, &diag, &inv_diag, &x, &b, &r, &tmp}) v->assign(n, 0.f);
  }
  int at(int i, int j) const { return (j + 1) * stride + (i + 1); }

  /// out = A in (interior cells).
  void apply(const std::vector<float>& in, std::vector<float>& out) const {
    for (int j = 0; j < ny; ++j) {
      const int row = at(0, j);
      const float* __restrict p = in.data() + row;
      float* __restrict o = out.data() + row;
      // West coupling of c is the east coupling of c - 1, north that of south.
      const float* __restrict e = ce.data() + row, * __restrict s = cs.data() + row, * __restrict d = diag.data() + row;
      for (int i = 0; i < nx; ++i)
        o[i] = d[i] * p[i] - (e[i - 1] * p[i - 1] + e[i] * p[i + 1] +
                              s[i - stride] * p[i - stride] + s[i] * p[i + stride]);
    }
  }

  /// Damped Jacobi sweeps on A x = b. from_zero: x is taken as 0 on entry
  /// (it need not be cleared), so the first sweep is x = weight * b / diag.
  void smooth(int sweeps, float weight, bool from_zero) const {
    int k = 0;
    if (from_zero && sweeps > 0) {
      for (std::size_t c = 0; c < x.size(); ++c) x[c] = weight * b[c] * inv_diag[c];
      k = 1;
    }
    for (; k < sweeps; ++k) {
      for (int j = 0; j < ny; ++j) {
        const int row = at(0, j);
        const float* __restrict p = x.data() + row;
        float* __restrict o = tmp.data() + row;
        const float *__restrict e = ce.data() + row, *__restrict s = cs.data() + row,
                    *__restrict id = inv_diag.data() + row, *__restrict bb = b.data() + row;
        for (int i = 0; i < nx; ++i) {
          // Solid and ghost cells have inv_diag 0 and stay 0.
          const float jac = (bb[i] + e[i - 1] * p[i - 1] + e[i] * p[i + 1] +
                             s[i - stride] * p[i - stride] + s[i] * p[i + stride]) *
                            id[i];
          o[i] = (1.f - weight) * p[i] + weight * jac;
        }
      }
      x.swap(tmp);
    }
  }

  void residual(const std::vector<float>& fluid) const {
    apply(x, r);
    float* __restrict rr = r.data();
    const float* __restrict bb = b.data();
    const float* __restrict fl = fluid.data();
    for (std::size_t c = 0; c < r.size(); ++c) rr[c] = (bb[c] - rr[c]) * fl[c];
  }
};

PressureMultigrid::PressureMultigrid(int nx, int ny, double dx, double dy,
                                     const std::vector<unsigned char>& solid, const OpenSides& open,
                                     const PressureSolveOptions& options)
    : options_(options) {
  INKFLOW_CHECK(nx > 0 && ny > 0 && dx > 0 && dy > 0);
  INKFLOW_CHECK_EQ(solid.size(), static_cast<std::size_t>(nx) * ny);
  levels_.push_back(std::make_unique<Level>(nx, ny));
  Level* fine = levels_.back().get();
  const float kx = static_cast<float>(1.0 / (dx * dx)), ky = static_cast<float>(1.0 / (dy * dy));
  auto fluid = [&](int i, int j) { return solid[static_cast<std::size_t>(j) * nx + i] == 0; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!fluid(i, j)) continue;
      const int c = fine->at(i, j);
      float d = 0;
      // West, east, north (j - 1), south (j + 1).
      if (i > 0) {
        if (fluid(i - 1, j)) fine->cw[c] = kx, d += kx;
      } else if (open.left) {
        d += kx;
      }
      if (i + 1 < nx) {
        if (fluid(i + 1, j)) fine->ce[c] = kx, d += kx;
      } else if (open.right) {
        d += kx;
      }
      if (j > 0) {
        if (fluid(i, j - 1)) fine->cn[c] = ky, d += ky;
      } else if (open.top) {
        d += ky;
      }
      if (j + 1 < ny) {
        if (fluid(i, j + 1)) fine->cs[c] = ky, d += ky;
      } else if (open.bottom) {
        d += ky;
      }
      fine->diag[c] = d;
    }
  // Coarser levels: 2 x 2 cells -> 1; couplings (sum of the two fine faces) / 8,
  // the Dirichlet part of the diagonal (sum over children) / 8: the operator
  // rediscretised at twice the spacing.
  while (levels_.back()->nx > 8 || levels_.back()->ny > 8) {
    const Level& f = *levels_.back();
    if (f.nx < 4 || f.ny < 4) break;
    auto c = std::make_unique<Level>((f.nx + 1) / 2, (f.ny + 1) / 2);
    for (int J = 0; J < c->ny; ++J)
      for (int I = 0; I < c->nx; ++I) {
        const int cc = c->at(I, J);
        float w = 0, e = 0, n = 0, s = 0, dir = 0;
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const int i = 2 * I + di, j = 2 * J + dj;
            if (i >= f.nx || j >= f.ny) continue;
            const int fc = f.at(i, j);
            if (f.diag[fc] == 0) continue;
            if (di == 0) w += f.cw[fc];
            if (di == 1 || i + 1 == f.nx) e += f.ce[fc];
            if (dj == 0) n += f.cn[fc];
            if (dj == 1 || j + 1 == f.ny) s += f.cs[fc];
            dir += f.diag[fc] - f.cw[fc] - f.ce[fc] - f.cn[fc] - f.cs[fc];
          }
        // Couplings inside the coarse cell cancel out of the coarse operator.
        c->cw[cc] = w / 8, c->ce[cc] = e / 8, c->cn[cc] = n / 8, c->cs[cc] = s / 8;
        c->diag[cc] = (w + e + n + s + dir) / 8;
      }
    levels_.push_back(std::move(c));
  }
  for (auto& v : work_) v.assign(levels_[0]->x.size(), 0.f);
  // Only east and south couplings are read from here on (the operator is symmetric).
  for (auto& l : levels_) {
    std::vector<float>().swap(l->cw);
    std::vector<float>().swap(l->cn);
  }
  // A tiny diagonal shift keeps closed pockets (and all-wall domains) definite.
  for (auto& l : levels_) {
    std::vector<float> fl(l->diag.size(), 0.f);
    for (std::size_t k = 0; k < l->diag.size(); ++k) {
      if (l->diag[k] <= 0) continue;
      l->diag[k] *= 1.0f + 1e-5f;
      l->inv_diag[k] = 1.0f / l->diag[k];
      fl[k] = 1.f;
    }
    fluid_.push_back(std::move(fl));
  }
}

PressureMultigrid::~PressureMultigrid() = default;
PressureMultigrid::PressureMultigrid(PressureMultigrid&&) noexcept = default;
PressureMultigrid& PressureMultigrid::operator=(PressureMultigrid&&) noexcept = default;

void PressureMultigrid::vcycle(std::size_t k) const {
  const Level& l = *levels_[k];
  const float w = static_cast<float>(options_.jacobi_weight);
  if (k + 1 == levels_.size()) {
    l.smooth(4 * (l.nx + l.ny), w, true);
    return;
  }
  if (options_.smoothing > 0) {
    l.smooth(options_.smoothing, w, true);
  } else {
    std::fill(l.x.begin(), l.x.end(), 0.f);
  }
  l.residual(fluid_[k]);
  const Level& c = *levels_[k + 1];
  for (int J = 0; J < c.ny; ++J)
    for (int I = 0; I < c.nx; ++I) {
      float s = 0;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int i = 2 * I + di, j = 2 * J + dj;
          if (i < l.nx && j < l.ny) s += l.r[l.at(i, j)];
        }
      c.b[c.at(I, J)] = 0.25f * s;
    }
  vcycle(k + 1);
  for (int j = 0; j < l.ny; ++j) {
    const float* cx = c.x.data() + c.at(0, j / 2);
    float* x = l.x.data() + l.at(0, j);
    const float* id = l.inv_diag.data() + l.at(0, j);
    for (int i = 0; i < l.nx; ++i) x[i] += cx[i / 2] * (id[i] != 0.f);
  }
  l.smooth(options_.smoothing, w, false);
}

std::vector<float> PressureMultigrid::apply(const std::vector<float>& p) const {
  const Level& l = *levels_[0];
  INKFLOW_CHECK_EQ(p.size(), static_cast<std::size_t>(l.nx) * l.ny);
  std::vector<float> in(l.x.size(), 0.f), out(l.x.size(), 0.f), res(p.size());
  for (int j = 0; j < l.ny; ++j)
    for (int i = 0; i < l.nx; ++i) in[l.at(i, j)] = p[static_cast<std::size_t>(j) * l.nx + i];
  l.apply(in, out);
  for (int j = 0; j < l.ny; ++j)
    for (int i = 0; i < l.nx; ++i) res[static_cast<std::size_t>(j) * l.nx + i] = out[l.at(i, j)];
  return res;
}

void PressureMultigrid::clear_work() const {
  for (auto& v : work_) std::fill(v.begin(), v.end(), 0.f);
  for (const auto& l : levels_)
    for (auto* v : {&l->x, &l->b, &l->r, &l->tmp}) std::fill(v->begin(), v->end(), 0.f);
}

PressureSolveReport PressureMultigrid::solve(const std::vector<float>& rhs,
                                             std::vector<float>& p) const {
  const Level& l = *levels_[0];
  const std::size_t n = static_cast<std::size_t>(l.nx) * l.ny;
  INKFLOW_CHECK_EQ(rhs.size(), n);
  if (p.size() != n) p.assign(n, 0.f);
  const std::size_t padded = l.x.size();
  // Padded work vectors: solution, residual, search direction, A d, preconditioned residual.
  std::vector<float>&X = work_[0], &R = work_[1], &D = work_[2], &Q = work_[3], &Z = work_[4];
  for (auto& v : work_)
    if (v.size() != padded) v.assign(padded, 0.f);
  double bnorm2 = 0;
  for (int j = 0; j < l.ny; ++j) {
    const int c0 = l.at(0, j);
    const float* pk = p.data() + static_cast<std::size_t>(j) * l.nx;
    const float* rk = rhs.data() + static_cast<std::size_t>(j) * l.nx;
    const float* fl = fluid_[0].data() + c0;
    float* x = X.data() + c0;
    float* b = l.b.data() + c0;
    for (int i = 0; i < l.nx; ++i) {
      x[i] = pk[i] * fl[i];
      b[i] = rk[i] * fl[i];
    }
    bnorm2 += dot8(b, b, l.nx);
  }
  PressureSolveReport rep;
  if (options_.method == PressureMethod::kJacobi) {
    // The papers' solver: plain Jacobi sweeps from p = 0.
    l.smooth(options_.jacobi_iterations, 1.0f, true);
    l.residual(fluid_[0]);
    rep.iterations = options_.jacobi_iterations;
    rep.relative_residual =
        bnorm2 > 0 ? std::sqrt(dot8(l.r.data(), l.r.data(), padded) / bnorm2) : 0;
    for (int j = 0; j < l.ny; ++j)
      for (int i = 0; i < l.nx; ++i) p[static_cast<std::size_t>(j) * l.nx + i] = l.x[l.at(i, j)];
    return rep;
  }
  if (bnorm2 == 0) {
    std::fill(p.begin(), p.end(), 0.f);
    return rep;
  }
  l.apply(X, R);
  double rnorm2 = 0;
  {
    const float* fl = fluid_[0].data();
    for (std::size_t c = 0; c < padded; ++c) R[c] = (l.b[c] - R[c]) * fl[c];
    rnorm2 = dot8(R.data(), R.data(), padded);
  }
  const double tol2 = options_.tolerance * options_.tolerance * bnorm2;
  auto precondition = [&]() {
    // One V-cycle on A z = r (the V-cycle starts from z = 0, so it is a fixed
    // symmetric linear operator: a valid CG preconditioner).
    std::copy(R.begin(), R.end(), l.b.begin());
    vcycle(0);
    std::copy(l.x.begin(), l.x.end(), Z.begin());
  };
  if (rnorm2 > tol2) {
    precondition();
    std::copy(Z.begin(), Z.end(), D.begin());
    double rz = dot8(R.data(), Z.data(), padded);
    while (rep.iterations < options_.max_iterations) {
      l.apply(D, Q);
      {
        const float* __restrict fl = fluid_[0].data();
        float* __restrict q = Q.data();
        for (std::size_t c = 0; c < padded; ++c) q[c] *= fl[c];
      }
      const double dq = dot8(D.data(), Q.data(), padded);
      if (dq <= 0) break;
      const float alpha = static_cast<float>(rz / dq);
      {
        float* __restrict x = X.data();
        float* __restrict r = R.data();
        const float* __restrict d = D.data();
        const float* __restrict q = Q.data();
        for (std::size_t c = 0; c < padded; ++c) {
          x[c] += alpha * d[c];
          r[c] -= alpha * q[c];
        }
      }
      rnorm2 = dot8(R.data(), R.data(), padded);
      ++rep.iterations;
      if (rnorm2 <= tol2) break;
      precondition();
      const double rz_new = dot8(R.data(), Z.data(), padded);
      const float beta = static_cast<float>(rz_new / rz);
      rz = rz_new;
      {
        float* __restrict d = D.data();
        const float* __restrict z = Z.data();
        for (std::size_t c = 0; c < padded; ++c) d[c] = z[c] + beta * d[c];
      }
    }
  }
  rep.relative_residual = std::sqrt(rnorm2 / bnorm2);
  for (int j = 0; j < l.ny; ++j)
    for (int i = 0; i < l.nx; ++i) p[static_cast<std::size_t>(j) * l.nx + i] = X[l.at(i, j)];
  return rep;
}

}  // namespace inkflow
