#include "core/animation/stroke_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/skeletal_deform.h"

namespace inkflow {

StrokeMesh instance_mesh(const SkeletalStroke& s, const StrokeInstance& in) {
  return instance_mesh(s, s.flesh, in);
}

StrokeMesh instance_mesh(const SkeletalStroke& s, const StrokeFlesh& flesh,
                         const StrokeInstance& in) {
  INKFLOW_CHECK_EQ(in.skeleton.size(), s.skeleton.size());
  INKFLOW_CHECK_EQ(in.alpha.size(), s.skeleton.size());
  StrokeMesh m;
  m.vertices = deform_flesh(flesh, in.skeleton);
  m.uv = flesh.uv;
  m.triangles = flesh.triangles;
  const std::vector<double> arc = cumulative_arc_length(s.skeleton);
  m.alpha.resize(m.vertices.size());
  for (std::size_t k = 0; k < m.vertices.size(); ++k) {
    const double sv = flesh.skeletal[k].x;
    std::size_t i = std::upper_bound(arc.begin(), arc.end(), sv) - arc.begin();
    i = std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, arc.size() - 2);
    const double span = arc[i + 1] - arc[i];
    const double f = span > 0 ? std::clamp((sv - arc[i]) / span, 0.0, 1.0) : 0.0;
    m.alpha[k] = static_cast<float>(in.alpha[i] * (1 - f) + in.alpha[i + 1] * f);
  }
  return m;
}

StrokeFlesh ribbon_flesh(const SkeletalStroke& s, int width, int height, const RibbonOptions& o) {
  INKFLOW_CHECK(width > 0 && height > 0 && o.spacing > 0);
  const StrokeFlesh& f = s.flesh;
  if (f.skeletal.empty() || s.skeleton.size() < 2) return f;
  double s0 = 1e30, s1 = -1e30;
  for (const Vec2& v : f.skeletal) s0 = std::min(s0, v.x), s1 = std::max(s1, v.x);
  s0 -= o.margin;  // the ink's soft tips
  s1 += o.margin;
  const int n = std::max(2, static_cast<int>(std::ceil((s1 - s0) / o.spacing)) + 1);
  const double step = (s1 - s0) / (n - 1);
  // Cross-section extents: each flesh vertex widens the two samples round it,
  // so the quad between them spans it.
  std::vector<double> lo(n, 1e30), hi(n, -1e30);
  for (const Vec2& v : f.skeletal) {
    const double x = step > 0 ? (v.x - s0) / step : 0.0;
    const int a = std::clamp(static_cast<int>(std::floor(x)), 0, n - 1),
              b = std::clamp(static_cast<int>(std::ceil(x)), 0, n - 1);
    for (int i = a; i <= b; ++i) lo[i] = std::min(lo[i], v.y), hi[i] = std::max(hi[i], v.y);
  }
  std::vector<Vec2> skeletal;
  for (int i = 0; i < n; ++i) {
    if (lo[i] > hi[i]) lo[i] = -o.margin, hi[i] = o.margin;  // no flesh here: a thin seam
    const double si = s0 + i * step;
    skeletal.push_back({si, lo[i] - o.margin});
    skeletal.push_back({si, hi[i] + o.margin});
  }
  StrokeFlesh r;
  r.skeletal = skeletal;
  r.vertices = deform_along(skeletal, s.skeleton);
  for (const Vec2& v : r.vertices) r.uv.push_back({v.x / width, v.y / height});
  for (int i = 0; i + 1 < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    r.triangles.push_back({a, c, d});
    r.triangles.push_back({a, d, b});
  }
  return r;
}

StrokeMesh painted_mesh(const SkeletalStroke& s) {
  return painted_mesh(s.flesh);
}

StrokeMesh painted_mesh(const StrokeFlesh& flesh) {
  StrokeMesh m;
  m.vertices = flesh.vertices;
  m.uv = flesh.uv;
  m.triangles = flesh.triangles;
  m.alpha.assign(m.vertices.size(), 1.f);
  return m;
}

}  // namespace inkflow
