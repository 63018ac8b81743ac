// Flow-field speed (issue 3): one stable-fluids step (advection, vorticity
// confinement, projection to <= 1% of the divergence before it) at 256^2 and
// 1024^2, and Jacobi-40 projection on the same step for comparison.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/field/stable_fluids.h"

namespace inkflow {
namespace {

std::vector<unsigned char> rocks(int n) {
  std::vector<unsigned char> s(static_cast<std::size_t>(n) * n, 0);
  const double c[3][3] = {{0.3, 0.4, 0.08}, {0.6, 0.65, 0.06}, {0.75, 0.3, 0.05}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (const auto& r : c)
        if (std::hypot((i + 0.5) / n - r[0], (j + 0.5) / n - r[1]) < r[2])
          s[static_cast<std::size_t>(j) * n + i] = 1;
  return s;
}

FluidSolver make_solver(int n) {
  FluidOptions o;
  o.pressure.tolerance = 0.01;  // divergence after projection <= 1% of before
  FluidSolver fs(n, n, {0, 0, n, n}, rocks(n), open_sides_for({1, 0.2}), o);
  FlowGrid drive(n, n, {0, 0, n, n});
  for (std::size_t c = 0; c < drive.size(); ++c) {
    drive.u[c] = 0.8f;
    drive.v[c] = 0.15f;
  }
  fs.set_drive(drive);
  for (int k = 0; k < 20; ++k) fs.step();
  return fs;
}

void BM_FluidStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  FluidSolver fs = make_solver(n);
  double reduction = 0;
  int iters = 0;
  for (auto _ : state) {
    fs.step();
    reduction += fs.last_projection().relative_residual;
    iters += fs.last_projection().iterations;
  }
  state.counters["div_after_over_before"] = reduction / state.iterations();
  state.counters["mgpcg_iterations"] = static_cast<double>(iters) / state.iterations();
}
BENCHMARK(BM_FluidStep)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

/// What 40 Jacobi sweeps from a zero pressure achieve on the same system, for
/// comparison with the MGPCG projection (the papers' solver).
void BM_Jacobi40DivergenceReduction(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  FluidOptions o;
  o.pressure.tolerance = 0.0;
  o.pressure.max_iterations = 0;
  FluidSolver fs = make_solver(n);
  const auto div = fs.divergence();
  PressureSolveOptions po;
  PressureMultigrid A(n, n, 1, 1, fs.solid(), open_sides_for({1, 0.2}), po);
  double ratio = 0;
  for (auto _ : state) {
    std::vector<float> b(div.size()), p(div.size(), 0.f), q(div.size());
    for (std::size_t c = 0; c < div.size(); ++c) b[c] = -div[c];
    // Diagonal from A applied to unit vectors is the stencil sum; reuse apply().
    std::vector<float> ones(div.size(), 1.f);
    std::vector<float> diag(div.size());
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * n + i;
        int k = 0;
        if (!fs.solid()[c]) {
          k += i == 0 || !fs.solid()[c - 1];
          k += i + 1 == n || !fs.solid()[c + 1];
          k += j == 0 ? 0 : !fs.solid()[c - n];
          k += j + 1 == n ? 0 : !fs.solid()[c + n];
        }
        diag[c] = static_cast<float>(k);
      }
    for (int it = 0; it < 40; ++it) {
      const auto ap = A.apply(p);
      for (std::size_t c = 0; c < p.size(); ++c)
        if (diag[c] > 0) q[c] = p[c] + (b[c] - ap[c]) / diag[c];
      p.swap(q);
    }
    const auto ap = A.apply(p);
    double r = 0, bb = 0;
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (diag[c] == 0) continue;
      r += (b[c] - ap[c]) * (b[c] - ap[c]);
      bb += b[c] * b[c];
    }
    ratio = std::sqrt(r / bb);
  }
  state.counters["div_after_over_before"] = ratio;
}
BENCHMARK(BM_Jacobi40DivergenceReduction)->Arg(256)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace inkflow
