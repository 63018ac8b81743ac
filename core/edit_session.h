// The model behind the interactive editor (issue 17): a project under edit
// (ProjectHistory), the painting and its strokes, and everything the editor
// shows rebuilt from the project as it changes: the water (estimated, drawn
// or corrected by brush), the obstacle and freeze masks, the flow regions
// and the field (FieldBuilder, warm-started while a gesture drags). The
// user interface (walkthrough/flow_editor.h) only turns input into edits
// and draws what this gives; core holds the model so tests need no GL.
#pragma once

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "core/field/build_field.h"
#include "core/project_history.h"
#include "core/regions.h"
#include "core/stroke.h"

namespace inkflow {

/// The strokes of a painting and which of them are water, as the caller
/// (the app, which can extract and identify them; core cannot) finds them.
struct IdentifiedWater {
  StrokeSet strokes;  ///< with their water flags set
  cv::Mat water;      ///< CV_8UC1 painting-sized, 255 = water
};

/// What the session starts from.
struct EditInputs {
  cv::Mat painting;  ///< CV_8UC3 BGR
  /// The strokes inside flow regions (painting pixels); called again when
  /// the regions change.
  std::function<StrokeSet(const FlowRegions& regions)> strokes;
  /// Which strokes are water inside region (CV_8UC1, 255 inside): with
  /// drawn empty, the water is estimated; else drawn is the water.
  std::function<IdentifiedWater(const StrokeSet& strokes, const cv::Mat& region,
                                const cv::Mat& drawn)>
      identify;
};

/// One state of the editor's world, built from one project.
struct EditView {
  cv::Mat region;     ///< CV_8UC1, 255 inside the flow regions (rectangles and polygons)
  cv::Mat water;      ///< CV_8UC1, 255 = water (drawn or estimated, then brushed)
  cv::Mat obstacles;  ///< CV_8UC1, 255 = obstacle (mask, polygons, ink masses, brush)
  cv::Mat freeze;     ///< CV_8UC1, 255 = frozen (or empty)
  Rect field_rect;    ///< the field's rectangle (the regions' bounding box)
  FieldResult field;
  int water_strokes = 0;  ///< strokes that move
  double seconds = 0;     ///< how long the field took
};

class EditSession {
 public:
  /// project: as read from path (saves go there).
  EditSession(EditInputs inputs, Project project, std::string path);

  ProjectHistory& history() { return history_; }
  const ProjectHistory& history() const { return history_; }
  const cv::Mat& painting() const { return inputs_.painting; }
  const std::string& path() const { return path_; }

  /// Everything the editor shows for project (the history's current one,
  /// or it with a gesture in progress on top). Masks, strokes and the
  /// field's stage 1 are rebuilt only when what they depend on changed;
  /// warm starts the solver from the previous view's velocity and
  /// max_steps >= 0 caps its steps (live updates while dragging).
  EditView view(const Project& project, bool warm = false, int max_steps = -1);

  /// Saves the current project to path() atomically.
  void save() { history_.save(path_); }

 private:
  EditInputs inputs_;
  ProjectHistory history_;
  std::string path_;
  // Caches, each keyed by the JSON of what it depends on.
  std::string strokes_key_, water_key_, obstacle_key_, builder_key_;
  cv::Mat region_, water_, obstacles_;
  StrokeSet strokes_, moving_;
  int moving_count_ = 0;
  Rect field_rect_;
  std::unique_ptr<FieldBuilder> builder_;
};

}  // namespace inkflow
