// A velocity field sampled on a regular grid of cells over a flow region
// (TVCG 2016 Sec. 4.3: the Nx x Ny grid every field stage works on).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// Nx x Ny cells covering the region rectangle exactly; cell (i, j) has its
/// centre at region.x + (i + 0.5) * cell_width(), region.y + (j + 0.5) *
/// cell_height() (painting pixels, origin top-left, y down). Velocities are in
/// painting pixels per frame, x right, y down; row-major, index j * nx + i.
struct FlowGrid {
  int nx = 0;
  int ny = 0;
  Rect region;
  std::vector<float> u;
  std::vector<float> v;

  FlowGrid() = default;
  /// Zero field. Checks nx, ny > 0 and a non-empty region.
  FlowGrid(int nx, int ny, const Rect& region);

  int index(int i, int j) const { return j * nx + i; }
  std::size_t size() const { return u.size(); }
  double cell_width() const { return static_cast<double>(region.width) / nx; }
  double cell_height() const { return static_cast<double>(region.height) / ny; }
  Vec2 cell_centre(int i, int j) const {
    return {region.x + (i + 0.5) * cell_width(), region.y + (j + 0.5) * cell_height()};
  }
  /// Continuous grid coordinates of a painting point (cell centres at integers).
  Vec2 to_grid(const Vec2& p) const {
    return {(p.x - region.x) / cell_width() - 0.5, (p.y - region.y) / cell_height() - 0.5};
  }
  Vec2 at(int i, int j) const { return {u[index(i, j)], v[index(i, j)]}; }
  void set(int i, int j, const Vec2& w) {
    u[index(i, j)] = static_cast<float>(w.x);
    v[index(i, j)] = static_cast<float>(w.y);
  }
  /// Bilinear velocity at a painting point (clamped to the grid).
  Vec2 sample(const Vec2& p) const;
  /// True when p (painting pixels) is off the grid's region or in a cell
  /// marked non-zero in blocked (nx * ny, row-major; empty = none blocked).
  bool blocked(const Vec2& p, const std::vector<unsigned char>& blocked) const;
};

/// Cell mask (nx * ny bytes, 1 = solid) from a painting-sized obstacle mask
/// (CV_8UC1, non-zero = obstacle): a cell is solid when at least half of the
/// painting pixels it covers are obstacle. Empty mask: all fluid.
std::vector<unsigned char> rasterize_obstacles(const cv::Mat& mask, int nx, int ny,
                                               const Rect& region);

/// Angle between two vectors, degrees in [0, 180]; 0 when either is zero.
double angle_between_deg(const Vec2& a, const Vec2& b);

}  // namespace inkflow
