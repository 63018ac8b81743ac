// The job of `inkflow transfer` (issue 14, TVCG 2016 Sec. 6.2): stroke
// pattern groups of a project whose water is painted are carried onto
// another painting (placed one by one, or tiled over a water polygon),
// blended in with the Poisson equation, and written as a project for the
// target that `animate`, `scene`, `view` and `web` run as they are.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/progress.h"
#include "core/project.h"
#include "core/transfer/group_fill.h"
#include "core/transfer/group_transfer.h"

namespace inkflow::pipeline {

/// One --place: where the groups' centre lands (target pixels), their scale
/// and rotation (degrees, clockwise on screen).
struct TransferPlace {
  Vec2 at;
  double scale = 1.0;
  double angle_deg = 0.0;
  std::string text;  ///< as the user gave it, for messages
};

struct TransferRequest {
  std::string from;         ///< the source project (its water painted)
  std::vector<int> groups;  ///< the source's group ids (inkflow groups --project)
  std::string to;           ///< the target painting
  std::vector<TransferPlace> places;
  std::string fill;               ///< a polygons file of the target's water ("" = none)
  std::string out;                ///< the target project to write
  std::string composite;          ///< the composite painting ("" = <out stem>_painting.png)
  std::optional<Vec2> direction;  ///< the target's flow (default: the source's, turned)
  GroupTransferOptions options;
  GroupFillOptions fill_options;
};

struct TransferSummary {
  int placements = 0;
  int strokes = 0;
  double source_density = 0;  ///< ink pixels per water pixel in the source's flow region
  double coverage = 0;        ///< the same in the target's region
  std::string composite, strokes_file;
  PoissonBlendReport blend;
};

/// The source project's groups as tiles, ready to be placed: prepares the
/// source as `inkflow animate` does (the same strokes, field and groups,
/// so the ids are `inkflow groups --project`'s). ids: the chosen groups
/// (empty: every group, in id order); InputError naming --groups for an id
/// the source does not have.
struct SourceTiles {
  std::vector<GroupTile> tiles;  ///< in ids' order
  cv::Mat painting;              ///< the source painting, CV_8UC3
  Project project;
  double density = 0;  ///< ink pixels per water pixel in the source's flow region
};
SourceTiles source_tiles(const std::string& project_path, const std::vector<int>& ids,
                         const GroupTransferOptions& options, ProgressSink& progress);

/// Where each tile lands for each place: the tiles move together about
/// their common centre (weighted by Ω's area) to place.at, scaled and
/// rotated; one GroupPlacement per tile per place, in that order. Throws
/// InputError naming the place when a tile's Ω would leave the target.
std::vector<GroupPlacement> placements_for(const std::vector<GroupTile>& tiles,
                                           const std::vector<TransferPlace>& places,
                                           const cv::Size& target);

/// Runs the whole job. All three outputs (the target project, its strokes
/// file beside it, the composite) appear together or not at all. InputError
/// naming the input for bad input (an unknown group id, a placement off the
/// target, a source painting that is missing, a fill polygon that crosses
/// itself or leaves the target, a fill no group fits in).
TransferSummary run_transfer(const TransferRequest& request, ProgressSink& progress);

}  // namespace inkflow::pipeline
