// Transferring stroke pattern groups onto another painting (TVCG 2016 Sec.
// 6.2): each chosen group is carried as a tile (its skeletal strokes and the
// footprint Ω they cover in the source), placed in the target by a
// similarity, re-deformed there (transform_stroke) and blended in with the
// Poisson equation (poisson_blend), so its strokes keep their shapes and
// relative ink density while taking on the target's paper tone.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/options_schema.h"
#include "core/stroke.h"
#include "core/transfer/poisson_blend.h"
#include "core/transfer/stroke_transform.h"

namespace inkflow {

struct GroupTransferOptions {
  /// Radius of the closing (dilation then erosion) that joins a group's
  /// stroke masks into one Ω, so thin strokes leave no seams between them.
  int close_radius = 6;
  /// Paper kept round the strokes inside Ω (a dilation after the closing):
  /// the blend carries the target's tone in across it.
  int paper_margin = 3;
  PoissonBlendOptions blend;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("close_radius", close_radius,
      {"px", Range::between(0, 64), "closing radius joining the group's stroke masks into Ω"});
    v("paper_margin", paper_margin,
      {"px", Range::between(0, 64), "paper kept round the strokes inside Ω"});
    v("blend", blend, {"", {}, "the Poisson blend"});
  }
};

/// One stroke pattern group ready to be moved.
struct GroupTile {
  int id = -1;                          ///< the group's id in the source (its PatternGroups index)
  std::vector<SkeletalStroke> strokes;  ///< source painting pixels
  cv::Mat omega;                        ///< CV_8UC1 of box's size, 255 = Ω
  cv::Rect box;                         ///< where omega lies in the source painting, pixels
  Vec2 centre;                          ///< Ω's centroid, source pixels (the default `about`)
  Vec2 direction{1, 0};                 ///< the source's flow direction at the group, unit
  double ink_area = 0;                  ///< pixels the strokes' flesh covers (no margin)
  double omega_area = 0;                ///< pixels of Ω
};

/// Builds a tile. strokes: the group's strokes (source pixels); source_size:
/// the source painting's size; direction: the source's flow there (any
/// length > 0). CHECKs that the strokes are not empty.
GroupTile make_group_tile(int id, const std::vector<SkeletalStroke>& strokes,
                          const cv::Size& source_size, const Vec2& direction,
                          const GroupTransferOptions& options = {});

/// A tile placed in the target.
struct GroupPlacement {
  int tile = 0;  ///< index into the tiles
  Similarity transform;
};

/// The affine matrix (2 x 3, CV_64F) of t: target = M * (source, 1).
cv::Mat similarity_matrix(const Similarity& t);

/// Ω of tile under t in the target: a CV_8UC1 mask (255 = Ω) over the
/// returned box (target pixels). nullopt when Ω does not lie inside the
/// target with one pixel to spare on every side (the blend needs its ∂Ω).
struct PlacedOmega {
  cv::Mat mask;
  cv::Rect box;
};
std::optional<PlacedOmega> place_omega(const GroupTile& tile, const Similarity& t,
                                       const cv::Size& target_size);

struct GroupTransferResult {
  cv::Mat composite;                    ///< the target with the groups blended in, CV_8UC3
  cv::Mat omega;                        ///< CV_8UC1 target-sized, 255 = the union of the placed Ω
  std::vector<SkeletalStroke> strokes;  ///< the transferred strokes, target pixels, ids 0..n-1
  std::vector<int> placement_of;        ///< per transferred stroke, its placement's index
  PoissonBlendReport blend;             ///< the largest figures over the placements
};

/// Places every tile and blends it into target in the placements' order (a
/// later one over an earlier one where they overlap). source: the source
/// painting (CV_8UC3); target: CV_8UC3. CHECKs that every placement fits
/// (place_omega): the caller checks user placements first.
GroupTransferResult transfer_groups(const cv::Mat& source, const std::vector<GroupTile>& tiles,
                                    const std::vector<GroupPlacement>& placements,
                                    const cv::Mat& target,
                                    const GroupTransferOptions& options = {});

}  // namespace inkflow
