// The painterly brush renderer (issue 15): every stroke drawn as a textured
// triangle strip along its spine, the brush's alpha texture (u along the
// stroke, v across) times the stroke's alpha, in the stroke's colour,
// blended source-over in the order given, onto a canvas colour or the
// source image. Needs a current OpenGL 3.3 core context (HeadlessGlContext
// or a window).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/painterly/brush_strokes.h"

namespace inkflow {

class BrushRenderer {
 public:
  /// brushes: CV_8UC1 alpha textures of one size (core/painterly/bristle_brush.h);
  /// a stroke's brush index is taken modulo their count.
  explicit BrushRenderer(const std::vector<cv::Mat>& brushes);
  ~BrushRenderer();
  BrushRenderer(const BrushRenderer&) = delete;
  BrushRenderer& operator=(const BrushRenderer&) = delete;

  /// Draws into the bound framebuffer (its whole viewport shows the
  /// painting rectangle view, painting pixels): first the canvas colour
  /// (BGR, 0..255) or behind (CV_8UC3 of the painting's size, when not
  /// empty), then the strokes in order. coverage: white paint on black
  /// instead (the strokes' accumulated alpha, for measuring).
  void draw(const std::vector<BrushStroke>& strokes, const Rect& view, const cv::Scalar& canvas,
            const cv::Mat& behind = cv::Mat(), bool coverage = false);

  /// Vertices of the last draw (6 per quad), for the bench.
  std::size_t last_vertices() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkflow
