#include "core/bspline.h"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {
namespace {
/// Fits with up to this many control points use the dense column-pivoting QR
/// (every stroke of an ordinary painting); longer ones a sparse QR.
constexpr int kDenseFitMaxControls = 64;
}  // namespace

std::vector<double> bspline_basis(const std::vector<double>& knots, int p, int n, double t) {
  INKFLOW_CHECK_EQ(static_cast<int>(knots.size()), n + p + 1);
  std::vector<double> N(knots.size() - 1, 0.0);
  const double lo = knots[p], hi = knots[n];
  t = std::clamp(t, lo, hi);
  // Degree 0: the span holding t (the last non-empty span for t == hi).
  int span = p;
  for (int i = p; i < n; ++i) {
    if (t >= knots[i] && t < knots[i + 1]) {
      span = i;
      break;
    }
    if (knots[i + 1] > knots[i]) span = i;
  }
  N[span] = 1.0;
  for (int d = 1; d <= p; ++d) {
    for (int i = 0; i + d + 1 < static_cast<int>(knots.size()); ++i) {
      double v = 0.0;
      const double a = knots[i + d] - knots[i];
      const double b = knots[i + d + 1] - knots[i + 1];
      if (a > 0.0) v += (t - knots[i]) / a * N[i];
      if (b > 0.0) v += (knots[i + d + 1] - t) / b * N[i + 1];
      N[i] = v;
    }
  }
  N.resize(n);
  return N;
}

Vec2 BSpline::evaluate(double t) const {
  const int n = static_cast<int>(control_points.size());
  const auto N = bspline_basis(knots, degree, n, t);
  Vec2 p{0.0, 0.0};
  for (int i = 0; i < n; ++i) p += control_points[i] * N[i];
  return p;
}

Polyline BSpline::sample(int n) const {
  INKFLOW_CHECK_GE(n, 2);
  Polyline out(n);
  for (int i = 0; i < n; ++i) out[i] = evaluate(t_min() + (t_max() - t_min()) * i / (n - 1));
  return out;
}

BSpline fit_bspline(const Polyline& points, const std::vector<double>& params, int degree,
                    const std::vector<double>& interior_knots) {
  INKFLOW_CHECK_GE(points.size(), 2u);
  INKFLOW_CHECK_EQ(points.size(), params.size());
  BSpline s;
  s.degree = degree;
  const double a = params.front(), b = params.back();
  for (int i = 0; i <= degree; ++i) s.knots.push_back(a);
  for (double k : interior_knots) s.knots.push_back(k);
  for (int i = 0; i <= degree; ++i) s.knots.push_back(b);
  const int n = static_cast<int>(interior_knots.size()) + degree + 1;
  const int m = static_cast<int>(points.size());
  // Weak smoothness on control polygon second differences (keeps empty spans defined).
  const double lambda = 1e-3;
  if (n > kDenseFitMaxControls) {
    // Each row holds degree + 1 basis values (the regulariser's three), so
    // the normal equations are banded: a sparse LDLT of them solves the same
    // least squares in O(m + n) where the dense QR takes O(m n^2) (a
    // 19000-px zigzag through a crisp net: 30 s); a sparse QR where they are
    // not positive definite.
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(m) * (degree + 1) + 3 * std::max(0, n - 2));
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m + std::max(0, n - 2), 2);
    for (int r = 0; r < m; ++r) {
      const auto N = bspline_basis(s.knots, degree, n, params[r]);
      for (int c = 0; c < n; ++c)
        if (N[c] != 0.0) entries.emplace_back(r, c, N[c]);
      rhs(r, 0) = points[r].x;
      rhs(r, 1) = points[r].y;
    }
    for (int c = 1; c + 1 < n; ++c) {
      entries.emplace_back(m + c - 1, c - 1, lambda);
      entries.emplace_back(m + c - 1, c, -2.0 * lambda);
      entries.emplace_back(m + c - 1, c + 1, lambda);
    }
    Eigen::SparseMatrix<double> A(m + std::max(0, n - 2), n);
    A.setFromTriplets(entries.begin(), entries.end());
    A.makeCompressed();
    const Eigen::SparseMatrix<double> At = A.transpose();
    const Eigen::SparseMatrix<double> AtA = At * A;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(AtA);
    Eigen::MatrixXd X;
    if (ldlt.info() == Eigen::Success) {
      X = ldlt.solve(At * rhs);
    } else {
      Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr(A);
      INKFLOW_CHECK(qr.info() == Eigen::Success);
      X = qr.solve(rhs);
    }
    s.control_points.resize(n);
    for (int c = 0; c < n; ++c) s.control_points[c] = {X(c, 0), X(c, 1)};
    return s;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m + std::max(0, n - 2), n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(A.rows(), 2);
  for (int r = 0; r < m; ++r) {
    const auto N = bspline_basis(s.knots, degree, n, params[r]);
    for (int c = 0; c < n; ++c) A(r, c) = N[c];
    rhs(r, 0) = points[r].x;
    rhs(r, 1) = points[r].y;
  }
  for (int c = 1; c + 1 < n; ++c) {
    A(m + c - 1, c - 1) = lambda;
    A(m + c - 1, c) = -2.0 * lambda;
    A(m + c - 1, c + 1) = lambda;
  }
  const Eigen::MatrixXd X = A.colPivHouseholderQr().solve(rhs);
  s.control_points.resize(n);
  for (int c = 0; c < n; ++c) s.control_points[c] = {X(c, 0), X(c, 1)};
  return s;
}

BSpline fit_uniform_bspline(const Polyline& points, int n_control) {
  INKFLOW_CHECK_GE(n_control, 4);
  auto params = cumulative_arc_length(points);
  const double total = params.back();
  if (total <= 0.0) {
    for (std::size_t i = 0; i < params.size(); ++i) params[i] = static_cast<double>(i);
  }
  const double a = params.front(), b = params.back();
  std::vector<double> interior;
  const int n_interior = n_control - 4;
  for (int i = 1; i <= n_interior; ++i) interior.push_back(a + (b - a) * i / (n_interior + 1));
  return fit_bspline(points, params, 3, interior);
}

BSpline fit_line(const Polyline& points) {
  INKFLOW_CHECK_GE(points.size(), 1u);
  Vec2 mean{0.0, 0.0};
  for (const auto& p : points) mean += p;
  mean = mean / static_cast<double>(points.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : points) {
    const Vec2 d = p - mean;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  Vec2 axis{std::cos(angle), std::sin(angle)};
  if (dot(points.back() - points.front(), axis) < 0.0) axis = -axis;
  double tmin = 0.0, tmax = 0.0;
  for (const auto& p : points) {
    const double t = dot(p - mean, axis);
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
  }
  BSpline s;
  s.degree = 1;
  s.knots = {0.0, 0.0, 1.0, 1.0};
  s.control_points = {mean + axis * tmin, mean + axis * tmax};
  return s;
}

}  // namespace inkflow
