#include "core/animation/stroke_mesh.h"

#include <algorithm>

#include "core/error.h"
#include "core/skeletal_deform.h"

namespace inkflow {

StrokeMesh instance_mesh(const SkeletalStroke& s, const StrokeInstance& in) {
  INKFLOW_CHECK_EQ(in.skeleton.size(), s.skeleton.size());
  INKFLOW_CHECK_EQ(in.alpha.size(), s.skeleton.size());
  StrokeMesh m;
  m.vertices = deform_flesh(s.flesh, in.skeleton);
  m.uv = s.flesh.uv;
  m.triangles = s.flesh.triangles;
  const std::vector<double> arc = cumulative_arc_length(s.skeleton);
  m.alpha.resize(m.vertices.size());
  for (std::size_t k = 0; k < m.vertices.size(); ++k) {
    const double sv = s.flesh.skeletal[k].x;
    std::size_t i = std::upper_bound(arc.begin(), arc.end(), sv) - arc.begin();
    i = std::clamp<std::size_t>(i == 0 ? 0 : i - 1, 0, arc.size() - 2);
    const double span = arc[i + 1] - arc[i];
    const double f = span > 0 ? std::clamp((sv - arc[i]) / span, 0.0, 1.0) : 0.0;
    m.alpha[k] = static_cast<float>(in.alpha[i] * (1 - f) + in.alpha[i + 1] * f);
  }
  return m;
}

StrokeMesh painted_mesh(const SkeletalStroke& s) {
  StrokeMesh m;
  m.vertices = s.flesh.vertices;
  m.uv = s.flesh.uv;
  m.triangles = s.flesh.triangles;
  m.alpha.assign(m.vertices.size(), 1.f);
  return m;
}

}  // namespace inkflow
