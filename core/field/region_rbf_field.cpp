#include "core/field/region_rbf_field.h"

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {

namespace {

struct BorderPixel {
  Vec2 p;
  Vec2 g;
};

std::vector<ControlVector> controls_at(const std::vector<BorderPixel>& border, int m) {
  std::map<std::pair<int, int>, std::pair<Vec2, Vec2>> blocks;  // sum of positions, gradients
  std::map<std::pair<int, int>, int> count;
  for (const auto& b : border) {
    const std::pair<int, int> key{static_cast<int>(b.p.x) / m, static_cast<int>(b.p.y) / m};
    auto& s = blocks[key];
    s.first = s.first + b.p;
    s.second = s.second + b.g;
    ++count[key];
  }
  std::vector<ControlVector> out;
  for (const auto& [key, s] : blocks) {
    const double n = count[key];
    const Vec2 g = s.second * (1.0 / n);
    if (norm(g) < 1e-3) continue;  // opposite sides of a thin part cancel
    const Vec2 t = normalized(Vec2{-g.y, g.x});
    out.push_back({s.first * (1.0 / n), t});
  }
  return out;
}

}  // namespace

RegionControls region_border_controls(const cv::Mat& mask, const RegionRbfOptions& o) {
  INKFLOW_CHECK(mask.type() == CV_8UC1 && o.min_controls >= 3 && o.max_controls >= o.min_controls);
  cv::Mat f, gx, gy;
  cv::Mat(mask != 0).convertTo(f, CV_32F, 1.0 / 255.0);
  cv::Sobel(f, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  std::vector<BorderPixel> border;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const Vec2 g{gx.at<float>(y, x), gy.at<float>(y, x)};
      if (norm(g) > 1e-4) border.push_back({{x + 0.5, y + 0.5}, g});
    }
  RegionControls out;
  if (border.empty()) return out;
  int lo = 2, hi = std::max(2, std::max(mask.cols, mask.rows));
  // The count falls (roughly) as M grows: the smallest M with count <= max.
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (static_cast<int>(controls_at(border, mid).size()) <= o.max_controls)
      hi = mid;
    else
      lo = mid + 1;
  }
  out.block = lo;
  out.controls = controls_at(border, lo);
  return out;
}

FlowGrid region_rbf_field(const cv::Mat& mask, int nx, int ny, const Rect& region,
                          const RegionRbfOptions& o) {
  const RegionControls c = region_border_controls(mask, o);
  if (c.controls.size() < 3)
    throw ProcessingError("RBF field: the region's border gives fewer than 3 control vectors");
  return thin_plate_field(c.controls, nx, ny, region);
}

}  // namespace inkflow
