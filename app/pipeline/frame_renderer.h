// The frames of a prepared animation (app/pipeline/animation_pipeline.h),
// drawn by the shared GL stroke renderer in a headless context.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow::pipeline {

/// Renders frames of a scene at W x H through headless GL; pixels outside the
/// flow regions are the painting's (resized) and never change, except where
/// a boat is drawn over them.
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
  /// The regions' bounding box in frame pixels (2 px wider, in the frame):
  /// GL draws and is read only there; the rest is outside_.
  cv::Rect box_;
};

}  // namespace inkflow::pipeline
