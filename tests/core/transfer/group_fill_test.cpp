// Filling a blank river with stroke groups (issue 14, "--fill"): on a river
// that bends through a right angle every placed footprint lies inside the
// water and clear of the others, the scales stay within ±15 %, each group
// turns with the river, the ink stops at the source's density, the tiles
// take turns, and the seed alone decides it all.
#include "core/transfer/group_fill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/field/flow_grid.h"
#include "core/polygon_mask.h"
#include "tests/core/transfer/transfer_fixtures.h"

namespace inkflow {
namespace {

constexpr double kDeg = 180.0 / M_PI;

/// A quarter annulus round (0, 800), radii 340..540, in an 800 x 800
/// target: a river entering at the left border, running right along the top
/// and bending down to leave through the bottom border (its ends are the
/// picture's edges, not banks).
const Vec2 kBend{0, 800};
Polyline bent_river() {
  Polyline p;
  for (int k = 0; k <= 30; ++k) {
    const double a = (-90.0 + 3.0 * k) / kDeg;
    p.push_back(kBend + Vec2{540 * std::cos(a), 540 * std::sin(a)});
  }
  for (int k = 30; k >= 0; --k) {
    const double a = (-90.0 + 3.0 * k) / kDeg;
    p.push_back(kBend + Vec2{340 * std::cos(a), 340 * std::sin(a)});
  }
  for (Vec2& v : p) v = {std::clamp(v.x, 0.0, 800.0), std::clamp(v.y, 0.0, 800.0)};
  return p;
}

TEST(GroupFill, TilesABentRiverInsideItsBanksFollowingItsTurn) {
  const std::vector<GroupTile> tiles = test::three_tiles();
  const Polyline river = bent_river();
  const cv::Size target(800, 800);
  const cv::Mat water = polygon_mask(river, target);
  const double density = 0.12;
  const Vec2 global = normalized(Vec2{1, 1});
  const GroupFill f = fill_with_groups(tiles, river, target, global, density);
  ASSERT_GE(f.placements.size(), 20u);
  cv::Mat count = cv::Mat::zeros(target, CV_8U);
  double worst_turn = 0, mean_turn = 0, lo = 10, hi = 0, s1 = 0, s2 = 0;
  int outside = 0;
  std::map<int, int> uses;
  for (const auto& p : f.placements) {
    const auto om = place_omega(tiles[p.tile], p.transform, target);
    ASSERT_TRUE(om.has_value());
    outside += cv::countNonZero(om->mask & ~water(om->box));
    cv::Mat one = om->mask / 255;
    count(om->box) += one;
    lo = std::min(lo, p.transform.scale), hi = std::max(hi, p.transform.scale);
    s1 += p.transform.scale, s2 += p.transform.scale * p.transform.scale;
    ++uses[p.tile];
    // The river's direction where the group lands: the circle's tangent.
    const Vec2 r = p.transform.to - kBend;
    const Vec2 tangent = normalized(Vec2{-r.y, r.x});  // clockwise on screen: right, then down
    const Vec2 placed = normalized(p.transform.apply_direction(tiles[p.tile].direction));
    const double turn = angle_between_deg(placed, tangent);
    worst_turn = std::max(worst_turn, turn);
    mean_turn += turn / f.placements.size();
  }
  double overlap = 0;
  cv::minMaxLoc(count, nullptr, &overlap);
  const double n = f.placements.size();
  const double sd = std::sqrt(std::max(0.0, s2 / n - (s1 / n) * (s1 / n)));
  int least = 1 << 30, most = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t)
    least = std::min(least, uses[static_cast<int>(t)]),
    most = std::max(most, uses[static_cast<int>(t)]);
  std::printf(
      "fill: %zu placements after %d spots, coverage %.3f (source %.3f); Ω pixels outside the "
      "water %d, most footprints on one pixel %.0f; scales %.3f..%.3f (s.d. %.3f); turn from the "
      "river's tangent mean %.1f max %.1f deg; tile uses %d..%d\n",
      f.placements.size(), f.attempts, f.coverage, density, outside, overlap, lo, hi, sd, mean_turn,
      worst_turn, least, most);
  EXPECT_EQ(outside, 0);
  EXPECT_LE(overlap, 1);
  EXPECT_GE(lo, 0.85 - 1e-9);
  EXPECT_LE(hi, 1.15 + 1e-9);
  EXPECT_GT(sd, 0.05);  // varied, not one scale
  EXPECT_LE(f.coverage, density * 1.02);
  EXPECT_GE(f.coverage, density * 0.6);
  EXPECT_LE(mean_turn, 6.0);
  EXPECT_LE(worst_turn, 12.0);
  EXPECT_GE(least, 0.4 * n / tiles.size());  // the tiles take turns (the large fit less often)
}

TEST(GroupFill, TheSeedDecidesEverything) {
  const std::vector<GroupTile> tiles = test::three_tiles();
  const Polyline river = bent_river();
  GroupFillOptions a, b;
  b.seed = 2;
  const GroupFill f1 = fill_with_groups(tiles, river, {800, 800}, {1, 1}, 0.12, a);
  const GroupFill f2 = fill_with_groups(tiles, river, {800, 800}, {1, 1}, 0.12, a);
  const GroupFill f3 = fill_with_groups(tiles, river, {800, 800}, {1, 1}, 0.12, b);
  ASSERT_EQ(f1.placements.size(), f2.placements.size());
  for (std::size_t k = 0; k < f1.placements.size(); ++k) {
    EXPECT_EQ(f1.placements[k].tile, f2.placements[k].tile);
    EXPECT_EQ(f1.placements[k].transform.to.x, f2.placements[k].transform.to.x);
    EXPECT_EQ(f1.placements[k].transform.scale, f2.placements[k].transform.scale);
    EXPECT_EQ(f1.placements[k].transform.angle_deg, f2.placements[k].transform.angle_deg);
  }
  int same = 0;
  for (std::size_t k = 0; k < std::min(f1.placements.size(), f3.placements.size()); ++k)
    same += distance(f1.placements[k].transform.to, f3.placements[k].transform.to) < 1;
  EXPECT_LT(same, 3);
}

TEST(GroupFill, TheEndsOfAClosedRiverDoNotTurnItsFlow) {
  // The same bend drawn wholly inside the picture: its two ends are
  // outline too, met head on by the flow.
  Polyline river;
  const Vec2 c{100, 700};
  for (int k = 0; k <= 30; ++k) {
    const double a = (-90.0 + 3.0 * k) / kDeg;
    river.push_back(c + Vec2{480 * std::cos(a), 480 * std::sin(a)});
  }
  for (int k = 30; k >= 0; --k) {
    const double a = (-90.0 + 3.0 * k) / kDeg;
    river.push_back(c + Vec2{300 * std::cos(a), 300 * std::sin(a)});
  }
  const WaterFlowDirection flow(polygon_mask(river, {800, 800}), 90);
  double worst = 0, mean = 0;
  int n = 0;
  for (double deg = -88; deg < 0; deg += 4)
    for (double r : {310.0, 390.0, 470.0}) {
      const Vec2 q = c + Vec2{r * std::cos(deg / kDeg), r * std::sin(deg / kDeg)};
      const Vec2 tangent{-std::sin(deg / kDeg), std::cos(deg / kDeg)};
      const double e = angle_between_deg(flow.at(q, normalized(Vec2{1, 1})), tangent);
      worst = std::max(worst, e), mean += e, ++n;
    }
  std::printf("closed river: flow off the tangent mean %.1f max %.1f deg (ends included)\n",
              mean / n, worst);
  EXPECT_LE(mean / n, 5.0);
  EXPECT_LE(worst, 16.0);
}

TEST(GroupFill, LocalDirectionFollowsANarrowBandAndFallsBackToTheGlobalInOpenWater) {
  cv::Mat band = cv::Mat::zeros(400, 400, CV_8U);
  // A band 40 px wide at 30 degrees (clockwise on screen) through the centre.
  const Vec2 d{std::cos(30 / kDeg), std::sin(30 / kDeg)};
  const Vec2 c{200, 200}, n = perp(d);
  fill_polygon(band, {c - 300 * d - 20 * n, c + 300 * d - 20 * n, c + 300 * d + 20 * n,
                      c - 300 * d + 20 * n});
  const Vec2 g{1, 0};
  const Vec2 along = local_flow_direction(band, c, g, 60);
  std::printf("band at 30 deg: local direction %.1f deg\n", std::atan2(along.y, along.x) * kDeg);
  EXPECT_LE(angle_between_deg(along, d), 6.0);
  const cv::Mat open(400, 400, CV_8U, cv::Scalar(255));
  EXPECT_LE(angle_between_deg(local_flow_direction(open, c, g, 60), g), 1e-6);
}

}  // namespace
}  // namespace inkflow
