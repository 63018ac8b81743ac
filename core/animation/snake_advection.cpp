#include "core/animation/snake_advection.h"

#include <algorithm>

#include "core/error.h"

namespace inkflow {

Polyline orient_downstream(const Polyline& p, const FlowGrid& f) {
  if (p.size() < 2) return p;
  double along = 0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    along += dot(p[k + 1] - p[k], f.sample(0.5 * (p[k] + p[k + 1])));
  if (along >= 0) return p;
  return Polyline(p.rbegin(), p.rend());
}

Polyline advect_snake(const Polyline& p, const FlowGrid& f, double step) {
  INKFLOW_CHECK(!p.empty());
  Polyline out(p.size());
  for (std::size_t k = 0; k + 1 < p.size(); ++k) out[k] = p[k + 1];
  const Vec2 u = f.sample(p.back());
  const double speed = norm(u);
  out.back() = speed > 1e-12 ? p.back() + u * (step / speed) : p.back();
  return out;
}

Polyline advect_snake_partial(const Polyline& p, const FlowGrid& f, double step, double t) {
  const Polyline next = advect_snake(p, f, step);
  Polyline out(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) out[k] = p[k] + (next[k] - p[k]) * t;
  return out;
}

}  // namespace inkflow
