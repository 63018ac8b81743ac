// The one stroke renderer that `inkflow animate` and the viewer share
// (issues 4 and 5): the background (the painting with its flow strokes
// inpainted), then every stroke's flesh mesh textured from the painting and
// drawn with its ink alpha. Ink is subtractive: a stroke darkens the
// background under it by painting / background at its texture coordinates,
// so a stroke at full ink in its painted place gives back the painting
// exactly; where strokes overlap their ink layers multiply, as layers of ink
// on paper do, so two half-faded strokes carry nearly the ink of one full one.
#pragma once

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/animation/stroke_mesh.h"  // StrokeMesh
#include "core/geometry.h"

namespace inkflow {

class StrokeRenderer {
 public:
  /// painting and background: CV_8UC3 BGR of the same size; keep_out:
  /// optional CV_8UC1 of that size, no ink is drawn where it is non-zero
  /// (obstacles, still ink); ink_share: optional CV_8UC1 of that size, how
  /// many strokes' meshes cover each pixel in their painted places
  /// (mesh_coverage): a stroke darkens by ratio^(1/count) there, so strokes
  /// overlapping in place give back the painting once (0 or empty = 1).
  /// Needs a current OpenGL 3.3 core context (HeadlessGlContext or a window).
  StrokeRenderer(const cv::Mat& painting, const cv::Mat& background,
                 const cv::Mat& keep_out = cv::Mat(), const cv::Mat& ink_share = cv::Mat());
  ~StrokeRenderer();
  StrokeRenderer(const StrokeRenderer&) = delete;
  StrokeRenderer& operator=(const StrokeRenderer&) = delete;

  /// Draws the background and the strokes into the bound framebuffer, showing
  /// the painting rectangle view over the whole viewport. clip: framebuffer
  /// pixels (origin top-left, y down) outside which nothing is drawn and the
  /// framebuffer keeps what it held (the GL scissor); empty = everywhere. Inside
  /// it the pixels are the same as drawn without it.
  void draw(const std::vector<StrokeMesh>& strokes, const Rect& view,
            const cv::Rect& clip = {}) const;

  /// Replaces the background's pixels inside box (painting pixels) with
  /// background's (CV_8UC3 of the painting's size), e.g. the water's moving
  /// texture at this frame. The ink's ratio texture stays as built.
  void update_background(const cv::Mat& background, const cv::Rect& box);

  /// The background itself (CV_8UC3 of the painting's size, BGR) for the
  /// caller to change inside box (painting pixels) before the next draw, in
  /// place of update_background's copy: a fine scan's texture box is
  /// millions of pixels a frame. The reference lives as long as the renderer.
  cv::Mat& edit_background(const cv::Rect& box);

  /// Keeps the background also resized (area averaging) to width x height,
  /// so drawing the whole painting into a viewport of that size starts with
  /// a plain copy instead of a textured quad (as a 1:1 view does).
  void set_copy_size(int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkflow
