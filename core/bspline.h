// Clamped B-spline curves in the plane, and their least-squares fitting.
// Used for the two levels of a skeletal stroke (TVCG 2016 Sec. 4.2): the
// skeleton path and the flow path.
#pragma once

#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// A clamped B-spline curve: degree p, knot vector of size n + p + 1 (first and
/// last knots repeated p + 1 times), n control points in painting pixels. The
/// parameter runs over [knots[p], knots[n]].
struct BSpline {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec2> control_points;

  double t_min() const { return knots[degree]; }
  double t_max() const { return knots[control_points.size()]; }
  /// Point on the curve at parameter t (clamped to the domain).
  Vec2 evaluate(double t) const;
  /// Evaluates n >= 2 points evenly spaced in parameter.
  Polyline sample(int n) const;
};

/// Basis function values N_{i,p}(t) for all i (size n), by Cox–de Boor.
std::vector<double> bspline_basis(const std::vector<double>& knots, int degree, int n_control,
                                  double t);

/// Least-squares fit of a clamped B-spline of the given degree to points with
/// parameters params (same size, increasing, first = knots front, last = knots back).
/// interior_knots: strictly inside (params.front(), params.back()), increasing;
/// the number of control points is interior_knots.size() + degree + 1. A small
/// second-difference regulariser keeps the system well posed when spans hold
/// few points. Requires points.size() >= 2. Up to 64 control points a dense
/// QR solves it, beyond a sparse one (the same least squares in O(points x
/// controls)).
BSpline fit_bspline(const Polyline& points, const std::vector<double>& params, int degree,
                    const std::vector<double>& interior_knots);

/// Fits a clamped cubic with n_control control points and uniform interior
/// knots, parameterised by chord length. Requires points.size() >= 2, n_control >= 4.
BSpline fit_uniform_bspline(const Polyline& points, int n_control);

/// The least-squares straight line through the points as a degree-1 B-spline
/// with two control points: the extreme projections of the points onto the
/// principal axis, ordered like the points.
BSpline fit_line(const Polyline& points);

}  // namespace inkflow
