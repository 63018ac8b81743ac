// The transfer editor (issue 17, "Groups and transfer"; TVCG 2016 Sec. 6.2):
// a source painting's stroke pattern groups are picked by clicking them on
// the source, placed on the target painting by clicking, dragged, scaled
// and rotated there, with the Poisson-blended composite updated live (the
// transfer command's own placement and blend), and the transfer project
// written by the command's own code. Undo and redo step through the picks
// and placements; scripts play it headless as for the flow editor.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/transfer/group_transfer.h"
#include "walkthrough/flow_editor.h"

namespace inkflow {

/// Where the chosen groups land together: their common centre at `at`
/// (target pixels), scaled, rotated (degrees, clockwise on screen).
struct TransferPlaceSpec {
  Vec2 at;
  double scale = 1.0;
  double angle_deg = 0.0;
};

struct TransferEditInputs {
  cv::Mat source;                ///< CV_8UC3, the source painting
  std::vector<GroupTile> tiles;  ///< every group of the source; tiles[k].id == k
  cv::Mat target;                ///< CV_8UC3, the painting the groups go onto
  /// The composite of groups at places (target-sized CV_8UC3); throws
  /// InputError naming the place when one puts a group off the target.
  std::function<cv::Mat(const std::vector<int>& groups,
                        const std::vector<TransferPlaceSpec>& places)>
      preview;
  /// Writes the transfer project; returns what it wrote (one line).
  std::function<std::string(const std::vector<int>& groups,
                            const std::vector<TransferPlaceSpec>& places)>
      write;
};

/// What a transfer editing session ended with.
struct TransferEditReport {
  FlowEditorReport run;
  std::vector<int> groups;  ///< picked, in id order
  std::vector<TransferPlaceSpec> places;
  cv::Mat composite;  ///< the last preview (empty when nothing is placed)
  int writes = 0;
};

/// Runs the transfer editor until it is closed (as run_flow_editor; the
/// options' animate, bare and particles are not used). Panels and script
/// names: "group" (an id: picks or drops it), "tool" ("place", "move"),
/// "select" (a place's index), "scale", "angle" (the selected place's),
/// "delete" (the selected place), "undo", "redo", "write", "quit".
TransferEditReport run_transfer_editor(const TransferEditInputs& inputs,
                                       const FlowEditorOptions& options);

}  // namespace inkflow
