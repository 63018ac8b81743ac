// Hand-made skeletal strokes and stroke groups for the transfer tests.
#pragma once

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/stroke.h"
#include "core/transfer/group_transfer.h"

namespace inkflow::test {

/// A straight stroke from a to b (source painting pixels), width px wide,
/// tapering over its last fifth at each end, with a flesh ribbon (two
/// vertices per skeleton point, 1 px apart) of a size x size painting.
inline SkeletalStroke line_stroke(const Vec2& a, const Vec2& b, double width, cv::Size size,
                                  int id = 0) {
  SkeletalStroke s;
  s.id = id;
  const double len = distance(a, b);
  const int n = std::max(2, static_cast<int>(std::ceil(len)) + 1);
  const Vec2 d = normalized(b - a), nrm = perp(d);
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    s.skeleton.push_back(a + t * (b - a));
    const double taper = std::min(1.0, std::min(t, 1 - t) / 0.2);
    s.width.push_back(std::max(1.0, width * (0.4 + 0.6 * taper)));
    s.ink.push_back(0.7);
  }
  for (int k = 0; k < n; ++k)
    for (int side : {-1, 1}) {
      s.flesh.vertices.push_back(s.skeleton[k] + (side * s.width[k] / 2) * nrm);
      s.flesh.uv.push_back(
          {s.flesh.vertices.back().x / size.width, s.flesh.vertices.back().y / size.height});
      s.flesh.skeletal.push_back({len * k / (n - 1), side * s.width[k] / 2});
    }
  for (int k = 0; k + 1 < n; ++k) {
    s.flesh.triangles.push_back({2 * k, 2 * k + 1, 2 * k + 2});
    s.flesh.triangles.push_back({2 * k + 1, 2 * k + 3, 2 * k + 2});
  }
  s.length = len;
  s.mean_width = width;
  s.ink_density = 0.7;
  return s;
}

/// Three horizontal groups of a 640 x 480 source: three strokes 60/50/40 px
/// long 9 px apart, two 80 px strokes, one 45 px stroke and a 20 px dot.
inline std::vector<GroupTile> three_tiles(const GroupTransferOptions& o = {}) {
  const cv::Size size(640, 480);
  std::vector<std::vector<SkeletalStroke>> g(3);
  g[0] = {line_stroke({100, 100}, {160, 100}, 4, size),
          line_stroke({108, 109}, {158, 109}, 4, size),
          line_stroke({112, 118}, {152, 118}, 3, size)};
  g[1] = {line_stroke({300, 200}, {380, 200}, 5, size),
          line_stroke({290, 211}, {370, 211}, 4, size)};
  g[2] = {line_stroke({450, 300}, {495, 300}, 4, size),
          line_stroke({470, 310}, {490, 310}, 3, size)};
  std::vector<GroupTile> tiles;
  for (int k = 0; k < 3; ++k) tiles.push_back(make_group_tile(k, g[k], size, {1, 0}, o));
  return tiles;
}

}  // namespace inkflow::test
