#include "core/field/singularities.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Direction angle of a cell: for axial fields half the stored angle.
double cell_angle(const FlowGrid& f, std::size_t c, bool axial) {
  const double a = std::atan2(f.v[c], f.u[c]);
  return axial ? 0.5 * a : a;
}
}  // namespace

double wrap_angle(double a, double period) {
  while (a > 0.5 * period) a -= period;
  while (a <= -0.5 * period) a += period;
  return a;
}

FlowGrid gaussian_smooth(const FlowGrid& f, double sigma) {
  if (sigma <= 0) return f;
  const int r = static_cast<int>(std::ceil(2.5 * sigma));
  std::vector<double> k(2 * r + 1);
  for (int d = -r; d <= r; ++d) k[d + r] = std::exp(-0.5 * d * d / (sigma * sigma));
  FlowGrid t = f, o = f;
  for (int pass = 0; pass < 2; ++pass) {
    const FlowGrid& src = pass == 0 ? f : t;
    FlowGrid& dst = pass == 0 ? t : o;
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i) {
        double su = 0, sv = 0, sw = 0;
        for (int d = -r; d <= r; ++d) {
          const int a = pass == 0 ? i + d : i, b = pass == 0 ? j : j + d;
          if (a < 0 || b < 0 || a >= f.nx || b >= f.ny) continue;
          const std::size_t c = static_cast<std::size_t>(b) * f.nx + a;
          su += k[d + r] * src.u[c], sv += k[d + r] * src.v[c], sw += k[d + r];
        }
        const std::size_t c = static_cast<std::size_t>(j) * f.nx + i;
        dst.u[c] = static_cast<float>(su / sw), dst.v[c] = static_cast<float>(sv / sw);
      }
  }
  return o;
}

std::string to_string(SingularityKind k) {
  switch (k) {
    case SingularityKind::kCentre:
      return "centre";
    case SingularityKind::kFocus:
      return "focus";
    case SingularityKind::kNode:
      return "node";
    case SingularityKind::kSaddle:
      return "saddle";
  }
  return "?";
}

double poincare_index(const FlowGrid& f, int i, int j, bool axial) {
  INKFLOW_CHECK(i >= 0 && j >= 0 && i + 1 < f.nx && j + 1 < f.ny);
  const std::size_t c[4] = {
      static_cast<std::size_t>(f.index(i, j)), static_cast<std::size_t>(f.index(i + 1, j)),
      static_cast<std::size_t>(f.index(i + 1, j + 1)), static_cast<std::size_t>(f.index(i, j + 1))};
  double total = 0;
  for (int k = 0; k < 4; ++k) {
    const double a = cell_angle(f, c[k], axial), b = cell_angle(f, c[(k + 1) % 4], axial);
    total += wrap_angle(b - a, axial ? kPi : 2 * kPi);
  }
  return total / (2 * kPi);
}

std::vector<Singularity> find_singularities(const FlowGrid& field_in, bool axial,
                                            const std::vector<unsigned char>& solid,
                                            const SingularityOptions& o) {
  const FlowGrid f = gaussian_smooth(field_in, o.smoothing);
  const int nx = f.nx, ny = f.ny;
  auto is_solid = [&](int i, int j) {
    return !solid.empty() && solid[static_cast<std::size_t>(j) * nx + i];
  };
  struct Hit {
    double x, y;
    int index;
    int count;
  };
  std::vector<Hit> hits;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if (is_solid(i, j) || is_solid(i + 1, j) || is_solid(i, j + 1) || is_solid(i + 1, j + 1))
        continue;
      bool zero = false;
      for (int d = 0; d < 4; ++d) {
        const std::size_t c = f.index(i + (d & 1), j + (d >> 1));
        if (std::hypot(f.u[c], f.v[c]) < 1e-6) zero = true;
      }
      if (zero) continue;
      const double idx = poincare_index(f, i, j, axial);
      const int rounded = static_cast<int>(std::lround(idx));
      if (rounded != 1 && rounded != -1) continue;
      if (std::abs(idx - rounded) > 0.25) continue;
      const double x = i + 0.5, y = j + 0.5;
      bool merged = false;
      for (auto& h : hits)
        if (h.index == rounded &&
            std::hypot(h.x / h.count - x, h.y / h.count - y) < o.merge_distance) {
          h.x += x, h.y += y, ++h.count;
          merged = true;
          break;
        }
      if (!merged) hits.push_back({x, y, rounded, 1});
    }
  std::vector<Singularity> out;
  for (const auto& h : hits) {
    const double gx = h.x / h.count, gy = h.y / h.count;
    Singularity s;
    s.index = h.index;
    s.position = {f.region.x + (gx + 0.5) * f.cell_width(),
                  f.region.y + (gy + 0.5) * f.cell_height()};
    if (h.index < 0) {
      s.kind = SingularityKind::kSaddle;
    } else {
      // Mean |cos| between the field and the radial direction on a ring.
      double sum = 0;
      int n = 0;
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * kPi * k / 24;
        const double x = gx + o.ring_radius * std::cos(a), y = gy + o.ring_radius * std::sin(a);
        const int i = static_cast<int>(std::lround(x)), j = static_cast<int>(std::lround(y));
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const double fa = cell_angle(f, f.index(i, j), axial);
        sum += std::abs(std::cos(fa - a));
        ++n;
      }
      const double c = n ? sum / n : 0.5;
      s.kind = c < 0.35 ? SingularityKind::kCentre
                        : (c > 0.8 ? SingularityKind::kNode : SingularityKind::kFocus);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace inkflow
