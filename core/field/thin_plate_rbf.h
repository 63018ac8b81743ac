// Thin-plate radial basis function interpolation (interactive vector fields
// for painterly rendering, Sec. "RBF field"): f(x) = Σ_i w_i U(|x - c_i|) +
// a0 + a1 x + a2 y with U(r) = r² log r, the weights subject to the side
// conditions Σ w_i = Σ w_i x_i = Σ w_i y_i = 0, so the interpolant reproduces
// every affine function exactly. One scalar interpolant per vector
// component; the (p + 3)² system is solved with Eigen.
#pragma once

#include <vector>

#include "core/field/flow_grid.h"
#include "core/geometry.h"

namespace inkflow {

/// U(r) = r² log r, 0 at r = 0 (r in any length unit; the fit uses pixels).
double thin_plate_kernel(double r);

/// A scalar thin-plate interpolant through (centres, values).
class ThinPlateRbf {
 public:
  ThinPlateRbf() = default;
  /// Fits the interpolant. centres: p >= 3 points, not all on one line
  /// (painting pixels); values: p values. CHECKs the sizes; a singular system
  /// (collinear centres, repeated centres) throws ProcessingError.
  ThinPlateRbf(const std::vector<Vec2>& centres, const std::vector<double>& values);
  double operator()(const Vec2& x) const;
  const std::vector<double>& weights() const { return w_; }
  /// a0, a1, a2 of the affine part.
  const std::vector<double>& affine() const { return a_; }

 private:
  std::vector<Vec2> c_;
  std::vector<double> w_, a_;
};

/// A control vector of a vector field: its place and value.
struct ControlVector {
  Vec2 position;  ///< painting pixels
  Vec2 value;     ///< any unit (the field's)
};

/// The vector field through the control vectors: two thin-plate
/// interpolants (x and y components) evaluated at the grid's cell centres.
/// grid: nx, ny and region of the result. Throws ProcessingError for a
/// singular set (fewer than 3 controls, all on one line).
FlowGrid thin_plate_field(const std::vector<ControlVector>& controls, int nx, int ny,
                          const Rect& region);

}  // namespace inkflow
