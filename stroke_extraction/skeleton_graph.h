// The skeleton graph of an ink mask: branches (simple pixel paths of the
// medial axis) meeting at junctions (TVCG 2016 Sec. 4.2: strokes that touch or
// cross are separated on this graph).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

/// A simple path of skeleton pixels between two ends.
struct SkeletonBranch {
  std::vector<cv::Point> pixels;  ///< ordered from end 0 to end 1
  int junction[2] = {-1, -1};     ///< junction id at each end, -1 = free end
  bool closed = false;            ///< a loop with no junction
};

/// Where three or more branches meet (pixels of the medial axis with three or
/// more arms, clustered; clusters joined by a branch shorter than the local
/// stroke width are merged: two strokes crossing at a shallow angle leave two
/// nearby forks).
struct SkeletonJunction {
  Vec2 centre;        ///< mean of its pixels, painting pixels
  double radius = 0;  ///< local ink half-width at the centre (distance transform), pixels
};

struct SkeletonGraph {
  std::vector<SkeletonBranch> branches;
  std::vector<SkeletonJunction> junctions;
};

struct SkeletonGraphOptions {
  /// Spurs (branches with a free end) shorter than spur_factor * local width + spur_min are pruned.
  double spur_factor = 0.7;
  double spur_min = 3.0;
  /// Junction clusters closer than merge_factor * local width (along a branch) merge.
  double merge_factor = 1.2;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("spur_factor", spur_factor,
      {"", Range::at_least(0),
       "spurs shorter than spur_factor * local width + spur_min are pruned"});
    v("spur_min", spur_min, {"px", Range::at_least(0), "see spur_factor"});
    v("merge_factor", merge_factor,
      {"", Range::at_least(0), "junction clusters closer than merge_factor * local width merge"});
  }
};

/// Thins the mask (Guo–Hall), finds junction and end pixels by the crossing
/// number, splits the skeleton into branches, merges close junctions and prunes
/// spurs. dist is the mask's L2 distance transform (CV_32F), for local widths.
SkeletonGraph build_skeleton_graph(const cv::Mat& mask, const cv::Mat& dist,
                                   const SkeletonGraphOptions& options = {});

}  // namespace inkflow
