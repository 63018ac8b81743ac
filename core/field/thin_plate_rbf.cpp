#include "core/field/thin_plate_rbf.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"

namespace inkflow {

double thin_plate_kernel(double r) {
  return r > 0 ? r * r * std::log(r) : 0.0;
}

ThinPlateRbf::ThinPlateRbf(const std::vector<Vec2>& centres, const std::vector<double>& values)
    : c_(centres) {
  INKFLOW_CHECK(centres.size() == values.size());
  const int p = static_cast<int>(centres.size());
  if (p < 3) throw ProcessingError("thin-plate RBF: needs at least 3 control points");
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(p + 3, p + 3);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(p + 3);
  for (int i = 0; i < p; ++i) {
    for (int j = 0; j < p; ++j) A(i, j) = thin_plate_kernel(distance(centres[i], centres[j]));
    A(i, p) = A(p, i) = 1;
    A(i, p + 1) = A(p + 1, i) = centres[i].x;
    A(i, p + 2) = A(p + 2, i) = centres[i].y;
    b(i) = values[i];
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (!lu.isInvertible())
    throw ProcessingError(
        "thin-plate RBF: the control points are degenerate (repeated or all on one line)");
  const Eigen::VectorXd x = lu.solve(b);
  w_.assign(x.data(), x.data() + p);
  a_ = {x(p), x(p + 1), x(p + 2)};
}

double ThinPlateRbf::operator()(const Vec2& q) const {
  double f = a_.empty() ? 0.0 : a_[0] + a_[1] * q.x + a_[2] * q.y;
  for (std::size_t i = 0; i < c_.size(); ++i) f += w_[i] * thin_plate_kernel(distance(q, c_[i]));
  return f;
}

FlowGrid thin_plate_field(const std::vector<ControlVector>& controls, int nx, int ny,
                          const Rect& region) {
  std::vector<Vec2> c;
  std::vector<double> fx, fy;
  for (const auto& k : controls) {
    c.push_back(k.position);
    fx.push_back(k.value.x);
    fy.push_back(k.value.y);
  }
  const ThinPlateRbf rx(c, fx), ry(c, fy);
  FlowGrid g(nx, ny, region);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 q = g.cell_centre(i, j);
      g.set(i, j, {rx(q), ry(q)});
    }
  return g;
}

}  // namespace inkflow
