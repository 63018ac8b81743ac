#include "core/field/flow_grid.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

FlowGrid::FlowGrid(int nx_, int ny_, const Rect& region_) : nx(nx_), ny(ny_), region(region_) {
  INKFLOW_CHECK(nx > 0 && ny > 0);
  INKFLOW_CHECK(!region.empty());
  u.assign(static_cast<std::size_t>(nx) * ny, 0.f);
  v.assign(static_cast<std::size_t>(nx) * ny, 0.f);
}

Vec2 FlowGrid::sample(const Vec2& p) const {
  const Vec2 g = to_grid(p);
  const double x = std::clamp(g.x, 0.0, nx - 1.0), y = std::clamp(g.y, 0.0, ny - 1.0);
  const int i0 = std::min(static_cast<int>(x), nx - 2 < 0 ? 0 : nx - 2);
  const int j0 = std::min(static_cast<int>(y), ny - 2 < 0 ? 0 : ny - 2);
  const int i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
  const double fx = x - i0, fy = y - j0;
  auto lerp2 = [&](const std::vector<float>& f) {
    const double a = f[index(i0, j0)] * (1 - fx) + f[index(i1, j0)] * fx;
    const double b = f[index(i0, j1)] * (1 - fx) + f[index(i1, j1)] * fx;
    return a * (1 - fy) + b * fy;
  };
  return {lerp2(u), lerp2(v)};
}

std::vector<unsigned char> rasterize_obstacles(const cv::Mat& mask, int nx, int ny,
                                               const Rect& region) {
  std::vector<unsigned char> solid(static_cast<std::size_t>(nx) * ny, 0);
  if (mask.empty()) return solid;
  INKFLOW_CHECK_EQ(mask.type(), CV_8U);
  const double cw = static_cast<double>(region.width) / nx;
  const double ch = static_cast<double>(region.height) / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int x0 = region.x + static_cast<int>(std::floor(i * cw));
      const int x1 = std::max(x0 + 1, region.x + static_cast<int>(std::floor((i + 1) * cw)));
      const int y0 = region.y + static_cast<int>(std::floor(j * ch));
      const int y1 = std::max(y0 + 1, region.y + static_cast<int>(std::floor((j + 1) * ch)));
      int in = 0, total = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) continue;
          ++total;
          in += mask.at<unsigned char>(y, x) != 0;
        }
      solid[static_cast<std::size_t>(j) * nx + i] = total > 0 && 2 * in >= total;
    }
  return solid;
}

double angle_between_deg(const Vec2& a, const Vec2& b) {
  const double na = norm(a), nb = norm(b);
  if (na <= 0 || nb <= 0) return 0.0;
  const double c = std::clamp(dot(a, b) / (na * nb), -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

bool FlowGrid::blocked(const Vec2& p, const std::vector<unsigned char>& cells) const {
  if (!region.contains(p)) return true;
  if (cells.empty()) return false;
  const Vec2 g = to_grid(p);
  const int i = std::clamp(static_cast<int>(std::lround(g.x)), 0, nx - 1);
  const int j = std::clamp(static_cast<int>(std::lround(g.y)), 0, ny - 1);
  return cells[index(i, j)] != 0;
}

}  // namespace inkflow
