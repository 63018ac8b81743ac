// The painterly editor (issue 17, "Painterly"; the painterly papers'
// interactive sessions): the painting `inkflow paint` makes of an image,
// with its regions outlined; a click selects a region, Shift+click merges
// the clicked one into it; a panel sets the selected region's field kind,
// angle and stroke parameters; vortex particles are added with a click,
// dragged, re-weighted with the wheel and deleted; the painting re-renders
// after every edit (the paint pipeline's own code, on a worker thread).
// Undo and redo step through the configs; Save writes paint.json
// atomically. Scripts play it headless as for the flow editor.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/painterly/paint_config.h"
#include "walkthrough/flow_editor.h"

namespace inkflow {

/// One painting of a config and where its regions are.
struct PaintPreview {
  cv::Mat painting;           ///< CV_8UC3, the image's size
  cv::Mat labels;             ///< CV_32S, each pixel's region (paint_regions)
  int base_count = 0;         ///< regions below this are mean-shift regions (after merges)
  std::vector<int> overlays;  ///< region base_count + j is the config's selector overlays[j]
};

struct PaintEditInputs {
  cv::Mat image;     ///< CV_8UC3, what is painted
  cv::Mat segments;  ///< CV_32S, the mean-shift ids (`paint --init`'s) before merges
  PaintConfig config;
  /// Paints a config (the paint pipeline; seconds; called on a worker
  /// thread, it makes its own GL context). Throws InputError for a bad config.
  std::function<PaintPreview(const PaintConfig& config)> render;
  /// Writes the config atomically (paint.json).
  std::function<void(const PaintConfig& config)> save;
};

struct PaintEditReport {
  FlowEditorReport run;
  PaintConfig config;  ///< as the session ended
  cv::Mat painting;    ///< the last painting shown
  int renders = 0;
};

/// Runs the editor until closed (as run_flow_editor). Script panels:
/// "tool" ("select", "particle"), "field" (a kind), "angle", "spacing",
/// "width_min", "width_max", "length_min", "length_max" (numbers), "curved"
/// (bool), "strength" (the next particle's Γ, px²/frame, > 0 clockwise),
/// "undo", "redo", "save", "quit"; a click selects (with "shift": true on
/// the mouse event, merges).
PaintEditReport run_paint_editor(const PaintEditInputs& inputs, const FlowEditorOptions& options);

}  // namespace inkflow
