#include "core/transfer/group_fill.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_mask.h"
#include "core/random_stream.h"

namespace inkflow {

namespace {

constexpr double kDeg = 180.0 / M_PI;

}  // namespace

WaterFlowDirection::WaterFlowDirection(const cv::Mat& water, double radius)
    : radius_(std::max(1, static_cast<int>(std::lround(radius)))) {
  INKFLOW_CHECK(water.type() == CV_8UC1 && radius > 0);
  water_ = water != 0;
  cv::Mat dist;
  cv::distanceTransform(water_, dist, cv::DIST_L2, cv::DIST_MASK_5);
  cv::Sobel(dist, gx_, CV_32F, 1, 0, 3);
  cv::Sobel(dist, gy_, CV_32F, 0, 1, 3);
}

Vec2 WaterFlowDirection::at(const Vec2& p, const Vec2& global) const {
  INKFLOW_CHECK(norm(global) > 0);
  const Vec2 g = normalized(global);
  const int cx = static_cast<int>(std::floor(p.x)), cy = static_cast<int>(std::floor(p.y));
  const cv::Rect win = cv::Rect(cx - radius_, cy - radius_, 2 * radius_ + 1, 2 * radius_ + 1) &
                       cv::Rect(0, 0, water_.cols, water_.rows);
  if (win.area() == 0) return g;
  const int stride = std::max(1, radius_ / 45);
  Vec2 d = g;
  for (int pass = 0; pass < 3; ++pass) {
    // Banks run along the flow: a boundary the flow would meet head on (a
    // cap closing the water) is weighted out by (1 - (n . d)^2)^2.
    double sxx = 0, sxy = 0, syy = 0, wsum = 0;
    for (int y = win.y; y < win.br().y; y += stride) {
      const uchar* in = water_.ptr<uchar>(y);
      const float* gx = gx_.ptr<float>(y);
      const float* gy = gy_.ptr<float>(y);
      for (int x = win.x; x < win.br().x; x += stride) {
        if (!in[x]) continue;
        const double m = std::hypot(gx[x], gy[x]);
        if (m < 0.5) continue;  // the ridge between two banks: no direction
        const double nx = gx[x] / m, ny = gy[x] / m;
        const double c = nx * d.x + ny * d.y;
        const double w = (1 - c * c) * (1 - c * c);
        sxx += w * nx * nx, sxy += w * nx * ny, syy += w * ny * ny, wsum += w;
      }
    }
    const double tr = sxx + syy;
    if (tr <= 1e-9) return g;
    const double disc = std::sqrt(std::max(0.0, 0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy));
    const double coherence = std::clamp(2 * disc / tr, 0.0, 1.0);
    // The principal axis points across the water; the flow runs along it.
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
    Vec2 along = perp(Vec2{std::cos(theta), std::sin(theta)});
    if (dot(along, d) < 0) along = along * -1.0;
    const Vec2 next = coherence * along + (1 - coherence) * g;
    if (norm(next) < 1e-9) return g;
    d = normalized(next);
  }
  return d;
}

Vec2 local_flow_direction(const cv::Mat& water, const Vec2& p, const Vec2& global, double radius) {
  return WaterFlowDirection(water, radius).at(p, global);
}

GroupFill fill_with_groups(const std::vector<GroupTile>& tiles, const Polyline& polygon,
                           const cv::Size& target, const Vec2& global, double density,
                           const GroupFillOptions& o) {
  INKFLOW_CHECK(!tiles.empty() && polygon.size() >= 3 && !polygon_self_intersects(polygon));
  INKFLOW_CHECK(density > 0 && density <= 1 && norm(global) > 0);
  GroupFill out;
  const cv::Mat water = polygon_mask(polygon, target);
  const double area = cv::countNonZero(water);
  if (area == 0) return out;
  cv::Mat allowed;
  cv::erode(water, allowed, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat occupied = cv::Mat::zeros(target, CV_8U);
  const WaterFlowDirection flow_of(water, o.direction_radius);
  const int g = std::max(0, static_cast<int>(std::lround(o.gap)));
  const cv::Mat gap_disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * g + 1, 2 * g + 1});
  // Candidate spots: a jittered grid over the polygon, finer than the tiles.
  double mean_area = 0;
  for (const auto& t : tiles) mean_area += t.omega_area / tiles.size();
  const double spacing = std::max(6.0, 0.4 * std::sqrt(mean_area));
  const cv::Rect bounds = cv::boundingRect(water);
  std::vector<int> uses(tiles.size(), 0);
  double ink = 0;
  for (int round = 0; round < o.rounds && ink < density * area; ++round) {
    RandomStream rng(stream_key(o.seed, 0x66696c6cULL /* "fill" */, round));
    std::vector<Vec2> spots;
    for (double y = bounds.y + 0.5 * spacing; y < bounds.br().y; y += spacing)
      for (double x = bounds.x + 0.5 * spacing; x < bounds.br().x; x += spacing) {
        const Vec2 p{x + rng.uniform(-0.5, 0.5) * spacing, y + rng.uniform(-0.5, 0.5) * spacing};
        const int px = std::clamp(static_cast<int>(p.x), 0, target.width - 1);
        const int py = std::clamp(static_cast<int>(p.y), 0, target.height - 1);
        if (allowed.at<uchar>(py, px)) spots.push_back(p);
      }
    for (std::size_t k = spots.size(); k > 1; --k)
      std::swap(spots[k - 1], spots[static_cast<std::size_t>(rng.integer(0, int(k) - 1))]);
    for (const Vec2& spot : spots) {
      if (ink >= density * area) break;
      ++out.attempts;
      // The least used tiles first (random among equals): no tile repeats
      // while another could stand there.
      std::vector<std::pair<double, int>> order;
      for (std::size_t t = 0; t < tiles.size(); ++t)
        order.emplace_back(uses[t] + rng.uniform(0, 0.9), static_cast<int>(t));
      std::sort(order.begin(), order.end());
      const Vec2 flow = flow_of.at(spot, global);
      for (std::size_t tries = 0; tries < std::min<std::size_t>(3, order.size()); ++tries) {
        const int t = order[tries].second;
        const GroupTile& tile = tiles[t];
        Similarity s;
        s.about = tile.centre;
        s.to = spot;
        s.scale = 1.0 + rng.uniform(-o.scale_jitter, o.scale_jitter);
        s.angle_deg =
            kDeg * (std::atan2(flow.y, flow.x) - std::atan2(tile.direction.y, tile.direction.x)) +
            rng.uniform(-o.angle_jitter_deg, o.angle_jitter_deg);
        while (s.angle_deg > 180) s.angle_deg -= 360;
        while (s.angle_deg <= -180) s.angle_deg += 360;
        const double add = tile.ink_area * s.scale * s.scale;
        if (ink + add > 1.02 * density * area) continue;  // no denser than the source
        const std::optional<PlacedOmega> om = place_omega(tile, s, target);
        if (!om) continue;
        if (cv::countNonZero(om->mask & ~allowed(om->box)) > 0) continue;
        if (cv::countNonZero(om->mask & occupied(om->box)) > 0) continue;
        // Accept: its footprint (and the gap round it) is taken.
        const cv::Rect grown =
            cv::Rect(om->box.x - g, om->box.y - g, om->box.width + 2 * g, om->box.height + 2 * g) &
            cv::Rect(0, 0, target.width, target.height);
        cv::Mat m = cv::Mat::zeros(grown.size(), CV_8U);
        om->mask.copyTo(m(cv::Rect(om->box.tl() - grown.tl(), om->box.size())));
        cv::dilate(m, m, gap_disc);
        occupied(grown) |= m;
        out.placements.push_back({t, s});
        ++uses[t];
        ink += add;
        break;
      }
    }
  }
  out.coverage = ink / area;
  return out;
}

}  // namespace inkflow
