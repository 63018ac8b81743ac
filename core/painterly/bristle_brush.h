// Procedural bristle brushes for painterly strokes (issue 15): alpha
// textures, u along the stroke (its length) and v across it. Each brush is a
// row of bristles of seeded thickness and load, darker and denser at the
// middle of the stroke, thinning out (dry) towards its tail, with soft sides
// and rounded ends.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace inkflow {

/// count brushes of width x height texels (u across width = along the
/// stroke, v across height = across it), CV_8UC1, 255 = full paint.
/// Deterministic for seed.
std::vector<cv::Mat> bristle_brushes(int count, std::uint64_t seed, int width = 128,
                                     int height = 32);

}  // namespace inkflow
