// Stable fluids (TVCG 2016 Sec. 5.1): projection, obstacles, open sides, forces.
#include "core/field/stable_fluids.h"

#include "core/random_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace inkflow {
namespace {

double l2(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += static_cast<double>(x) * x;
  return std::sqrt(s);
}

std::vector<unsigned char> disc(int nx, int ny, double cx, double cy, double r) {
  std::vector<unsigned char> s(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s[static_cast<std::size_t>(j) * nx + i] = std::hypot(i + 0.5 - cx, j + 0.5 - cy) < r;
  return s;
}

TEST(StableFluids, ProjectionRemovesDivergenceOfARandomField) {
  for (const auto& [nx, ny, w, h] : {std::tuple{64, 64, 256, 256}, std::tuple{96, 40, 300, 200}}) {
    FluidSolver fs(nx, ny, {0, 0, w, h}, disc(nx, ny, nx * 0.4, ny * 0.5, ny * 0.15),
                   open_sides_for({1, 0}));
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> d(-1.f, 1.f);
    for (auto& x : fs.u_faces()) x = d(rng);
    for (auto& x : fs.v_faces()) x = d(rng);
    fs.enforce_boundaries();
    const double before = l2(fs.divergence());
    fs.project();
    const double after = l2(fs.divergence());
    EXPECT_GT(before, 1.0);
    EXPECT_LE(after, 0.01 * before) << nx << "x" << ny;
    EXPECT_LE(fs.last_projection().relative_residual, 1e-3);
    std::printf("%dx%d: divergence %.3g -> %.3g in %d MGPCG iterations\n", nx, ny, before, after,
                fs.last_projection().iterations);
  }
}

TEST(StableFluids, VectorisedAdvectionAgreesWithTheScalarPath) {
  // Random face velocities, most within one cell per step (the vectorised
  // rows), some beyond (their faces go the scalar way in both), on a grid
  // whose cells are not square.
  for (const float scale : {0.6f, 2.5f}) {
    const std::vector<unsigned char> none(48 * 30, 0);
    FluidSolver a(48, 30, {0, 0, 240, 90}, none, open_sides_for({1, 0}));
    FluidSolver b(48, 30, {0, 0, 240, 90}, none, open_sides_for({1, 0}));
    RandomStream rng(stream_key(5, 1));
    for (std::size_t k = 0; k < a.u_faces().size(); ++k)
      a.u_faces()[k] = b.u_faces()[k] = static_cast<float>(rng.uniform(-scale, scale) * 5);
    for (std::size_t k = 0; k < a.v_faces().size(); ++k)
      a.v_faces()[k] = b.v_faces()[k] = static_cast<float>(rng.uniform(-scale, scale) * 3);
    const std::vector<float> u0 = a.u_faces();
    a.advect(false);
    b.advect(true);
    double worst = 0, moved = 0;
    for (std::size_t k = 0; k < u0.size(); ++k) {
      worst = std::max(worst, static_cast<double>(std::abs(a.u_faces()[k] - b.u_faces()[k])));
      moved = std::max(moved, static_cast<double>(std::abs(a.u_faces()[k] - u0[k])));
    }
    for (std::size_t k = 0; k < a.v_faces().size(); ++k)
      worst = std::max(worst, static_cast<double>(std::abs(a.v_faces()[k] - b.v_faces()[k])));
    std::printf("advection, speeds up to %.1f cells/step: vectorised vs scalar %.2g\n", scale,
                worst);
    EXPECT_LT(worst, 1e-4);
    EXPECT_GT(moved, 0.1);  // it did advect
  }
}

TEST(StableFluids, NoFlowIntoAnObstacleAndStreamPassesItsSides) {
  const int n = 96;
  const auto solid = disc(n, n, 40, 48, 10);
  FluidSolver fs(n, n, {0, 0, 384, 384}, solid, open_sides_for({1, 0}));
  FlowGrid drive(n, n, {0, 0, 384, 384});
  for (std::size_t c = 0; c < drive.size(); ++c) drive.u[c] = 1.f;
  fs.set_drive(drive);
  NullProgress np;
  fs.run_to_steady_state(1e-4, 400, np);
  const FlowGrid f = fs.velocity();
  double mean = 0;
  int cnt = 0;
  for (std::size_t c = 0; c < f.size(); ++c)
    if (!solid[c]) mean += std::hypot(f.u[c], f.v[c]), ++cnt;
  mean /= cnt;
  // Normal velocity into the rock, sampled on a circle 1.5 cells outside it.
  double worst = 0;
  for (int k = 0; k < 180; ++k) {
    const double a = 2 * 3.14159265358979 * k / 180;
    const Vec2 nrm{std::cos(a), std::sin(a)};
    const Vec2 p = Vec2(40 * 4.0, 48 * 4.0) + nrm * (11.5 * 4.0);
    worst = std::max(worst, std::abs(dot(f.sample(p), nrm)));
  }
  EXPECT_LT(worst, 0.35 * mean);  // on the circle the flow turns; the faces themselves:
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n; ++i)
      if (solid[j * n + i] != solid[j * n + i - 1]) {
        EXPECT_LE(std::abs(fs.u_faces()[j * (n + 1) + i]), 0.01 * mean);
      }
  // The stream speeds up beside the rock and slows in front of it.
  const Vec2 side = f.sample({160, 192 - 13 * 4.0}), front = f.sample({160 - 13 * 4.0, 192});
  EXPECT_GT(norm(side), 1.1 * norm(front));
  EXPECT_LT(l2(fs.divergence()) / std::sqrt(static_cast<double>(n * n)), 1e-3);
}

TEST(StableFluids, ScribbleDrivesTheWaterAlongIt) {
  const int n = 64;
  FluidSolver fs(n, n, {0, 0, 256, 256}, std::vector<unsigned char>(n * n, 0),
                 open_sides_for({0, 1}));
  fs.set_scribbles({Scribble{{{128, 20}, {128, 236}}, 2.0}});
  NullProgress np;
  fs.run_to_steady_state(1e-4, 300, np);
  const Vec2 on = fs.velocity().sample({128, 128});
  EXPECT_GT(on.y, 1.0);
  EXPECT_LT(std::abs(on.x), 0.2);
}

TEST(StableFluids, MovingObjectPushesTheWater) {
  const int n = 64;
  FluidSolver fs(n, n, {0, 0, 256, 256}, std::vector<unsigned char>(n * n, 0),
                 open_sides_for({1, 0}));
  fs.set_moving_objects({MovingObject{{128, 128}, {1.5, 0}, 20}});
  for (int k = 0; k < 30; ++k) fs.step();
  const FlowGrid f = fs.velocity();
  EXPECT_GT(f.sample({128, 128}).x, 0.3);
  // Water parts around it: ahead of the boat it moves sideways away from its axis.
  EXPECT_LT(f.sample({150, 110}).y, 0.0);
  EXPECT_GT(f.sample({150, 146}).y, 0.0);
}

// Issue 18: hostile forces (a scribble of 1e30 px/frame, an object with a
// non-finite or astronomically fast velocity and a radius of 1e300 px, a NaN
// initial velocity) neither crash nor read outside the grid: every face stays
// finite and within the CFL-style limit, and the sane scribble still works.
TEST(StableFluids, HostileForcesAreClampedToTheCflLimit) {
  const int n = 32;
  FluidSolver fs(n, n, {0, 0, 128, 128}, std::vector<unsigned char>(n * n, 0),
                 open_sides_for({1, 0}));
  FlowGrid nan_field(n, n, {0, 0, 128, 128});
  for (auto& u : nan_field.u) u = std::nanf("");
  fs.set_velocity(nan_field);
  fs.set_scribbles({Scribble{{{10, 64}, {118, 64}}, 1e30, 1e300},
                    Scribble{{{64, 10}, {std::nan(""), 100}}, 2.0}});
  fs.set_moving_objects({MovingObject{{64, 64}, {1e300, -1e300}, 1e300},
                         MovingObject{{std::nan(""), 64}, {1, 0}, 10},
                         MovingObject{{-1e18, 1e18}, {1, 1}, 5}});
  for (int k = 0; k < 20; ++k) fs.step();
  const double m = fs.max_speed();
  EXPECT_NEAR(m, 64 * 4.0, 1e-9);  // 64 cells of 4 px per frame
  double largest = 0;
  for (const auto* f : {&fs.u_faces(), &fs.v_faces()})
    for (float x : *f) {
      ASSERT_TRUE(std::isfinite(x));
      largest = std::max(largest, static_cast<double>(std::abs(x)));
    }
  EXPECT_LE(largest, m * (1 + 1e-6));
  EXPECT_GT(largest, 1.0);  // the clamped scribble still drives the water
}

}  // namespace
}  // namespace inkflow
