// The animation pipeline of `inkflow animate` (issue 4), shared with the
// viewer and the tests: a project file in, everything the frames need out
// (strokes, obstacles, field, stroke pattern groups, timeline, inpainted
// background), and a frame renderer on the shared GL stroke renderer.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/field/build_field.h"
#include "core/progress.h"
#include "core/project.h"
#include "core/stroke.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::app {

/// The project file's "animation" section: {"groups": PatternGroupOptions,
/// "timeline": TimelineOptions}, defaults filled in.
nlohmann::json animation_schema();

/// Everything the frames of one project need.
struct AnimationScene {
  cv::Mat painting;    ///< CV_8UC3
  cv::Mat background;  ///< the painting with the animated strokes inpainted
  cv::Mat obstacles;   ///< CV_8UC1, 255 = obstacle (no moving ink drawn there)
  cv::Mat region;      ///< CV_8UC1, 255 = inside the flow regions
  StrokeSet strokes;
  FieldResult field;
  PatternGroups groups;
  PatternGroupOptions group_options;
  TimelineOptions timeline_options;
  std::unique_ptr<StrokeTimeline> timeline;  ///< refers to strokes.strokes
  std::vector<StrokeFlesh> ribbons;          ///< render mesh per stroke (ribbon_flesh)
  /// Meshes to draw at a frame: the still strokes in place, the instances.
  std::vector<StrokeMesh> meshes(double frame) const;
  /// Strokes that move (and were inpainted away).
  std::size_t animated_count() const;
  /// The options in force, as the project's "animation" section.
  nlohmann::json options_json() const;
};

/// Builds the scene from a project file (already read). loop_frames (> 0:
/// the animation repeats after that many frames; 0: no loop) and seed, when
/// given, override the project's animation.timeline values. project_path
/// names the file in messages. Throws InputError for bad input.
std::unique_ptr<AnimationScene> prepare_animation(const Project& project,
                                                  const std::string& project_path,
                                                  std::optional<int> loop_frames,
                                                  std::optional<std::uint64_t> seed,
                                                  ProgressSink& progress);

/// Renders frames of a scene at W x H through headless GL; pixels outside the
/// flow regions are the painting's (resized) and never change.
class FrameRenderer {
 public:
  FrameRenderer(const AnimationScene& scene, int width, int height);
  /// The frame as CV_8UC3 BGR, width x height.
  cv::Mat render(double frame);

 private:
  const AnimationScene& scene_;
  HeadlessGlContext gl_;
  std::unique_ptr<StrokeRenderer> renderer_;
  cv::Mat outside_, inside_;
};

}  // namespace inkflow::app
