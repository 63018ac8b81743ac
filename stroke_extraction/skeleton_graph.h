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
  /// In a mesh (SkeletonGraphOptions::mesh_min_cycles): a contact of a net of
  /// touching arcs, through which no stroke is traced.
  bool in_mesh = false;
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
  /// Clusters merge shortest link first, first only while the merged
  /// cluster's junction pixels span at most merge_span_factor * local width +
  /// merge_span_min pixels (longer side of their bounding box), so a net of
  /// touching arcs keeps one junction per contact and shows as a mesh (below).
  double merge_span_factor = 3.0;
  double merge_span_min = 4.0;
  /// A mesh (a net of touching arcs, such as fish-scale waves, not strokes
  /// crossing): a component of the junction graph with at least
  /// mesh_min_cycles independent cycles and at most mesh_cycle_length pixels
  /// of skeleton per cycle. Its junctions keep merge_span_factor's bound;
  /// elsewhere clusters merge as merge_factor alone says.
  int mesh_min_cycles = 10;
  double mesh_cycle_length = 24.0;  ///< pixels

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("spur_factor", spur_factor,
      {"", Range::at_least(0),
       "spurs shorter than spur_factor * local width + spur_min are pruned"});
    v("spur_min", spur_min, {"px", Range::at_least(0), "see spur_factor"});
    v("merge_factor", merge_factor,
      {"", Range::at_least(0), "junction clusters closer than merge_factor * local width merge"});
    v("merge_span_factor", merge_span_factor,
      {"", Range::at_least(0),
       "a merged junction cluster spans at most merge_span_factor * local width + merge_span_min"});
    v("merge_span_min", merge_span_min, {"px", Range::at_least(0), "see merge_span_factor"});
    v("mesh_min_cycles", mesh_min_cycles,
      {"", Range::at_least(1),
       "a junction-graph component with this many cycles and at most mesh_cycle_length px of "
       "skeleton per cycle is a net: no stroke is traced through its junctions"});
    v("mesh_cycle_length", mesh_cycle_length, {"px", Range::at_least(0), "see mesh_min_cycles"});
  }
};

/// Thins the mask (Guo–Hall), finds junction and end pixels by the crossing
/// number, splits the skeleton into branches, merges close junctions and prunes
/// spurs, and marks the junctions of meshes. dist is the mask's L2 distance
/// transform (CV_32F), for local widths.
SkeletonGraph build_skeleton_graph(const cv::Mat& mask, const cv::Mat& dist,
                                   const SkeletonGraphOptions& options = {});

}  // namespace inkflow
