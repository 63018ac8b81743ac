// Filling a blank river with transferred stroke pattern groups (TVCG 2016
// Sec. 6.2, issue 14 "--fill"): tiles are thrown into the water polygon in a
// seeded random order, each with a scale within ±scale_jitter and turned so
// the group's source flow follows the polygon's local direction (its long
// axis round the spot, leaning to the global direction where the water is
// wide), accepted only where its footprint Ω lies inside the polygon and
// clear of every earlier one, until the ink covers as much of the polygon as
// it covered of the source's water.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/transfer/group_transfer.h"

namespace inkflow {

struct GroupFillOptions {
  std::uint64_t seed = 1;          ///< every random choice comes from it
  double scale_jitter = 0.15;      ///< scales drawn uniformly in [1 - j, 1 + j]
  double angle_jitter_deg = 6.0;   ///< rotations drawn within ± this round the flow's
  double gap = 4.0;                ///< paper kept between two footprints, pixels
  double direction_radius = 90.0;  ///< half-side of the window giving the local direction, px
  int rounds = 8;                  ///< passes over the candidate spots at most

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("seed", seed, {"", {}, "every random choice of the fill comes from it"});
    v("scale_jitter", scale_jitter,
      {"", Range::between(0, 0.5), "scales drawn uniformly in [1 - j, 1 + j]"});
    v("angle_jitter_deg", angle_jitter_deg,
      {"deg", Range::between(0, 45), "rotations drawn within this round the local flow's"});
    v("gap", gap, {"px", Range::between(0, 200), "paper kept between two footprints"});
    v("direction_radius", direction_radius,
      {"px", Range::between(4, 10000), "half-side of the window giving the local direction"});
    v("rounds", rounds, {"", Range::between(1, 100), "passes over the candidate spots at most"});
  }
};

/// The flow direction a water outline suggests (issue 14: the fill's
/// rotations follow the target's flow): along the banks. The gradient of
/// the distance to the banks points across the water; its structure tensor
/// over the window of half-side radius round the point gives the across
/// direction as its principal axis, and the flow is perpendicular to it,
/// turned to agree with the global direction and leaning to it where the
/// tensor is isotropic (weight (λ1 - λ2) / (λ1 + λ2): open water). Three
/// passes, each weighting a gradient n by (1 - (n . d)^2)^2 against the
/// previous pass's flow d (the first: the global direction), so a boundary
/// the flow meets head on (the end of a lake) does not turn it.
class WaterFlowDirection {
 public:
  /// water: CV_8UC1, 255 = water (target pixels); radius > 0, pixels.
  WaterFlowDirection(const cv::Mat& water, double radius);
  /// The unit flow direction at p (target pixels); global: any length > 0.
  Vec2 at(const Vec2& p, const Vec2& global) const;

 private:
  int radius_;
  cv::Mat water_;    ///< CV_8UC1, 255 = water
  cv::Mat gx_, gy_;  ///< CV_32F, the gradient of the distance to the banks
};

/// WaterFlowDirection(water, radius).at(p, global) (one query).
Vec2 local_flow_direction(const cv::Mat& water, const Vec2& p, const Vec2& global, double radius);

struct GroupFill {
  std::vector<GroupPlacement> placements;
  double coverage = 0;  ///< ink pixels placed / polygon pixels
  int attempts = 0;     ///< spots tried
};

/// Places tiles inside polygon (target pixels; must not self-intersect:
/// CHECKed) over a target of target_size until the placed ink covers
/// density (ink pixels per polygon pixel, in (0, 1]) of it or the rounds
/// are spent. global: the target's flow direction (any length > 0).
/// Deterministic for a seed.
GroupFill fill_with_groups(const std::vector<GroupTile>& tiles, const Polyline& polygon,
                           const cv::Size& target_size, const Vec2& global, double density,
                           const GroupFillOptions& options = {});

}  // namespace inkflow
