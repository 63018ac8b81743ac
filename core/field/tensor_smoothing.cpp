#include "core/field/tensor_smoothing.h"

#include <cmath>

#include "core/error.h"

namespace inkflow {

void tensor_smooth(FlowGrid& f, const Vec2& direction, const std::vector<unsigned char>& skip,
                   const TensorSmoothingOptions& o) {
  INKFLOW_CHECK(skip.empty() || skip.size() == f.size());
  const Vec2 g = normalized(direction);
  const int nx = f.nx, ny = f.ny;
  const std::size_t n = f.size();
  std::vector<double> tu(n, 0), tv(n, 0), wt(n, 0), speed(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    if (!skip.empty() && skip[c]) continue;
    const double a = std::atan2(f.v[c], f.u[c]);
    const double m = std::hypot(f.u[c], f.v[c]);
    speed[c] = m;
    tu[c] = m * std::cos(2 * a), tv[c] = m * std::sin(2 * a);
    wt[c] = 1;
  }
  if (o.sigma > 0) {
    const int r = static_cast<int>(std::ceil(2.5 * o.sigma));
    std::vector<double> k(2 * r + 1);
    for (int d = -r; d <= r; ++d) k[d + r] = std::exp(-0.5 * d * d / (o.sigma * o.sigma));
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<double> au(n, 0), av(n, 0), aw(n, 0);
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double su = 0, sv = 0, sw = 0;
          for (int d = -r; d <= r; ++d) {
            const int a = pass == 0 ? i + d : i, b = pass == 0 ? j : j + d;
            if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
            const std::size_t c = static_cast<std::size_t>(b) * nx + a;
            su += k[d + r] * tu[c], sv += k[d + r] * tv[c], sw += k[d + r] * wt[c];
          }
          const std::size_t c = static_cast<std::size_t>(j) * nx + i;
          au[c] = su, av[c] = sv, aw[c] = sw;
        }
      tu.swap(au), tv.swap(av), wt.swap(aw);
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!skip.empty() && skip[c]) continue;
    if (speed[c] <= 0 || (tu[c] == 0 && tv[c] == 0)) continue;
    // Major eigenvector of [[tu, tv], [tv, -tu]]: angle half of atan2(tv, tu).
    const double a = 0.5 * std::atan2(tv[c], tu[c]);
    Vec2 e{std::cos(a), std::sin(a)};
    if (dot(e, g) < 0) e = -e;
    f.u[c] = static_cast<float>(e.x * speed[c]);
    f.v[c] = static_cast<float>(e.y * speed[c]);
  }
}

}  // namespace inkflow
