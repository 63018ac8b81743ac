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

FluidSolver make_solver(int n, bool jacobi = false) {
  FluidOptions o;
  o.pressure.tolerance = 0.01;  // divergence after projection <= 1% of before
  if (jacobi) o.pressure.method = PressureMethod::kJacobi;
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

/// The same step with the papers' pressure solve, 40 Jacobi sweeps from p = 0
/// (the reference the issue compares with), measured on the same machine in
/// the same run; div_after_over_before shows how much less it achieves.
void BM_FluidStepJacobi40(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  FluidSolver fs = make_solver(n, true);
  double reduction = 0;
  for (auto _ : state) {
    fs.step();
    reduction += fs.last_projection().relative_residual;
  }
  state.counters["div_after_over_before"] = reduction / state.iterations();
}
BENCHMARK(BM_FluidStepJacobi40)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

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
    std::vector<float> b(div.size()), p(div.size(), 0.f), q(div.size(), 0.f);
    for (std::size_t c = 0; c < div.size(); ++c) b[c] = -div[c];
    // The diagonal of A: apply it to delta combs 3 cells apart (the 5-point
    // stencil of one delta never reaches another).
    std::vector<float> diag(div.size(), 0.f);
    for (int oy = 0; oy < 3; ++oy)
      for (int ox = 0; ox < 3; ++ox) {
        std::vector<float> e(div.size(), 0.f);
        for (int j = oy; j < n; j += 3)
          for (int i = ox; i < n; i += 3) e[static_cast<std::size_t>(j) * n + i] = 1.f;
        const auto ae = A.apply(e);
        for (int j = oy; j < n; j += 3)
          for (int i = ox; i < n; i += 3)
            diag[static_cast<std::size_t>(j) * n + i] = ae[static_cast<std::size_t>(j) * n + i];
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

/// A projection from a cold start (pressure 0) of a random field at 256^2 to
/// <= 1% of its divergence: what one step costs when the flow changes abruptly.
void BM_ColdProjection(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  FluidOptions o;
  o.pressure.tolerance = 0.01;
  double ratio = 0, iters = 0;
  FluidSolver fs(n, n, {0, 0, n, n}, rocks(n), open_sides_for({1, 0}), o);
  for (auto _ : state) {
    state.PauseTiming();
    fs.clear_pressure();
    std::uint32_t x = 12345;
    auto rnd = [&]() {
      x = x * 1664525u + 1013904223u;
      return static_cast<float>(x >> 8) / 16777216.0f - 0.5f;
    };
    for (auto& f : fs.u_faces()) f = rnd();
    for (auto& f : fs.v_faces()) f = rnd();
    state.ResumeTiming();
    const auto rep = fs.project();
    ratio += rep.relative_residual;
    iters += rep.iterations;
  }
  state.counters["div_after_over_before"] = ratio / state.iterations();
  state.counters["mgpcg_iterations"] = iters / state.iterations();
}
BENCHMARK(BM_ColdProjection)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inkflow
