// The background behind the moving strokes (TVCG 2016 Sec. 5.5): the painting
// with its flow strokes removed, the paper under them inpainted, so no stroke
// is seen twice once it moves.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/stroke.h"

namespace inkflow {

/// CV_8UC1 painting-sized mask of the strokes' flesh meshes (255 inside),
/// grown by margin.
cv::Mat stroke_mask(const std::vector<SkeletalStroke>& strokes, cv::Size size, int margin = 2);

/// How many of the meshes' triangles cover each pixel, counted as GL
/// rasterizes them (pixel (i, j) is covered when the point (i + 0.5, j + 0.5)
/// of painting pixels lies inside a triangle; a ribbon folding over itself
/// at a bend covers its pixels twice, as GL draws them twice). CV_8UC1 of size, saturating at 255.
/// The renderer gives each mesh the share 1/count of the darkening at a pixel, so overlapping
/// strokes in their painted places give back the painting once, not twice.
cv::Mat mesh_coverage(const std::vector<StrokeFlesh>& meshes, cv::Size size);

}  // namespace inkflow
