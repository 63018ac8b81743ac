#include "core/transfer/stroke_transform.h"

#include <cmath>

#include "core/error.h"

namespace inkflow {

Vec2 Similarity::apply_direction(const Vec2& d) const {
  const double a = angle_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  // y down: a positive angle turns clockwise on screen.
  return Vec2{c * d.x - s * d.y, s * d.x + c * d.y} * scale;
}

Vec2 Similarity::apply(const Vec2& p) const {
  return to + apply_direction(p - about);
}

SkeletalStroke transform_stroke(const SkeletalStroke& in, const Similarity& t,
                                const cv::Size& target) {
  INKFLOW_CHECK(t.scale > 0 && target.width > 0 && target.height > 0);
  const double s = t.scale;
  SkeletalStroke out = in;
  for (Vec2& p : out.skeleton) p = t.apply(p);
  for (double& w : out.width) w *= s;
  for (BSpline* b : {&out.skeleton_path, &out.flow_path}) {
    // A B-spline is affine invariant: its control points carry the curve.
    for (Vec2& c : b->control_points) c = t.apply(c);
    for (double& k : b->knots) k *= s;  // arc lengths
  }
  for (Vec2& v : out.flesh.vertices) v = t.apply(v);
  out.flesh.uv.resize(out.flesh.vertices.size());
  for (std::size_t k = 0; k < out.flesh.vertices.size(); ++k)
    out.flesh.uv[k] = {out.flesh.vertices[k].x / target.width,
                       out.flesh.vertices[k].y / target.height};
  for (Vec2& st : out.flesh.skeletal) st = st * s;
  out.length *= s;
  out.mean_width *= s;
  out.oscillation.magnitude *= s;
  out.oscillation.frequency /= s;  // waves per pixel; the number of waves is kept
  return out;
}

}  // namespace inkflow
