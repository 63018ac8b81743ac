#include "core/bspline.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace inkflow {
namespace {

TEST(BSplineBasis, PartitionOfUnity) {
  const std::vector<double> knots{0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1};
  for (double t = 0; t <= 1.0; t += 0.05) {
    const auto N = bspline_basis(knots, 3, 6, t);
    double sum = 0;
    for (double v : N) {
      EXPECT_GE(v, -1e-12);
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << t;
  }
}

TEST(BSplineFit, ReproducesACubicExactly) {
  // A cubic polynomial curve lies in the spline space, so least squares recovers it.
  Polyline pts;
  std::vector<double> params;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0;
    params.push_back(t);
    pts.push_back({10 + 50 * t, 5 + 3 * t - 8 * t * t + 6 * t * t * t});
  }
  const BSpline s = fit_bspline(pts, params, 3, {0.25, 0.5, 0.75});
  EXPECT_EQ(s.control_points.size(), 7u);
  for (int i = 0; i <= 60; ++i) {
    const Vec2 p = s.evaluate(params[i]);
    EXPECT_NEAR(p.x, pts[i].x, 1e-3);
    EXPECT_NEAR(p.y, pts[i].y, 1e-3);
  }
}

// A long wavy path (like one traced through a crisp fish-scale net) with 200
// controls: past 64 the fit solves the banded normal equations sparsely; its
// controls are the dense least squares' own (Eigen's QR on the same system).
TEST(BSplineFit, ALongFitWithManyControlsIsTheLeastSquaresOne) {
  Polyline pts;
  std::vector<double> params;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 0.5;
    pts.push_back({t, 9 * std::sin(t / 6) + 2 * std::sin(t / 23)});
    params.push_back(t);
  }
  std::vector<double> interior;
  const int n_interior = 196;
  for (int i = 1; i <= n_interior; ++i) interior.push_back(2000.0 * i / (n_interior + 1));
  const BSpline s = fit_bspline(pts, params, 3, interior);
  ASSERT_EQ(s.control_points.size(), 200u);
  // The dense reference: data rows and the second-difference rows (1e-3).
  const int n = 200, m = static_cast<int>(pts.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m + n - 2, n),
                  rhs = Eigen::MatrixXd::Zero(m + n - 2, 2);
  for (int r = 0; r < m; ++r) {
    const auto N = bspline_basis(s.knots, 3, n, params[r]);
    for (int c = 0; c < n; ++c) A(r, c) = N[c];
    rhs(r, 0) = pts[r].x;
    rhs(r, 1) = pts[r].y;
  }
  for (int c = 1; c + 1 < n; ++c) {
    A(m + c - 1, c - 1) = 1e-3;
    A(m + c - 1, c) = -2e-3;
    A(m + c - 1, c + 1) = 1e-3;
  }
  const Eigen::MatrixXd X = A.colPivHouseholderQr().solve(rhs);
  double worst = 0;
  for (int c = 0; c < n; ++c)
    worst = std::max({worst, std::abs(X(c, 0) - s.control_points[c].x),
                      std::abs(X(c, 1) - s.control_points[c].y)});
  EXPECT_LT(worst, 1e-6);
  // And it follows the path: within 0.5 px of every point.
  double off = 0;
  for (int r = 0; r < m; r += 7) off = std::max(off, distance(s.evaluate(params[r]), pts[r]));
  EXPECT_LT(off, 0.5);
}

TEST(BSplineFit, UniformFiveControlPointsFollowsASineArc) {
  Polyline pts;
  for (int i = 0; i <= 100; ++i)
    pts.push_back({static_cast<double>(i), 10 * std::sin(i / 100.0 * 3.14159)});
  const BSpline s = fit_uniform_bspline(pts, 5);
  ASSERT_EQ(s.control_points.size(), 5u);
  const auto samples = s.sample(50);
  double worst = 0;
  for (const auto& p : samples)
    worst = std::max(worst, std::abs(p.y - 10 * std::sin(p.x / 100.0 * 3.14159)));
  EXPECT_LT(worst, 0.3);
}

TEST(BSplineFit, LineThroughCollinearPoints) {
  const Polyline pts{{0, 0}, {1, 2}, {2, 4}, {3, 6}};
  const BSpline l = fit_line(pts);
  EXPECT_EQ(l.degree, 1);
  EXPECT_NEAR(l.control_points.front().x, 0, 1e-9);
  EXPECT_NEAR(l.control_points.back().y, 6, 1e-9);
  EXPECT_NEAR(l.evaluate(0.5).y, 3, 1e-9);
}

}  // namespace
}  // namespace inkflow
