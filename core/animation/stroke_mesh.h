// What the stroke renderer draws: a stroke's flesh mesh deformed along the
// skeleton of one of its animated instances, with the ink alpha per vertex.
#pragma once

#include <array>
#include <vector>

#include "core/animation/stroke_timeline.h"
#include "core/geometry.h"
#include "core/stroke.h"

namespace inkflow {

struct StrokeMesh {
  std::vector<Vec2> vertices;                 ///< painting pixels
  std::vector<Vec2> uv;                       ///< into the painting, [0, 1]
  std::vector<float> alpha;                   ///< ink alpha per vertex
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices
};

/// The stroke's flesh re-deformed along the instance's skeleton (skeletal
/// coordinates, Hsu et al.), alpha per vertex interpolated from the
/// instance's per-skeleton-point alpha at the vertex's arc length.
StrokeMesh instance_mesh(const SkeletalStroke& stroke, const StrokeInstance& instance);

/// The stroke as painted, at full ink.
StrokeMesh painted_mesh(const SkeletalStroke& stroke);

}  // namespace inkflow
