// Small hand-made inputs for the animation tests: uniform fields and straight strokes.
#pragma once

#include "core/field/flow_grid.h"
#include "core/stroke.h"

namespace inkflow::test {

/// A uniform field v over region, nx x ny cells.
inline FlowGrid uniform_field(const Rect& region, const Vec2& v, int nx = 64, int ny = 64) {
  FlowGrid f(nx, ny, region);
  for (std::size_t c = 0; c < f.size(); ++c) {
    f.u[c] = static_cast<float>(v.x);
    f.v[c] = static_cast<float>(v.y);
  }
  return f;
}

/// A straight stroke from a to b: skeleton of points + 1 points, a line flow path.
inline SkeletalStroke line_stroke(int id, const Vec2& a, const Vec2& b, int points = 1) {
  SkeletalStroke s;
  s.id = id;
  for (int k = 0; k <= points; ++k)
    s.skeleton.push_back(a + (b - a) * (static_cast<double>(k) / points));
  s.length = distance(a, b);
  s.flow_path.degree = 1;
  s.flow_path.knots = {0, 0, 1, 1};
  s.flow_path.control_points = {a, b};
  return s;
}

}  // namespace inkflow::test
