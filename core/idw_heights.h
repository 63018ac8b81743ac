// Heights of an object's surface from its height scribbles (TVCG 2016 Sec.
// 4.1: the 2.5D object is lifted by scribbled heights, the outline staying at
// height 0), by inverse distance weighting (Shepard).
#pragma once

#include <vector>

#include "core/geometry.h"
#include "core/project.h"

namespace inkflow {

/// Heights at points (painting pixels) by inverse distance weighting of the
/// height scribbles' points (resampled every 2 px, each at its scribble's
/// height, painting pixels) and of the closed outline's points (resampled
/// every 2 px) at height 0: h(p) = sum w_i h_i / sum w_i, w_i = 1 / d_i^power
/// (exact at a sample). No scribbles: all 0. Result: one height per point.
std::vector<double> idw_heights(const std::vector<Vec2>& points, const Polyline& outline,
                                const std::vector<HeightScribble>& scribbles, double power);

}  // namespace inkflow
