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

/// The same with another flesh for the stroke (e.g. its ribbon_flesh).
StrokeMesh instance_mesh(const SkeletalStroke& stroke, const StrokeFlesh& flesh,
                         const StrokeInstance& instance);

struct RibbonOptions {
  double spacing = 8.0;  ///< pixels of arc length between cross-sections
  double margin = 2.0;   ///< pixels added on both sides of the flesh's extent and beyond its ends
};

/// A coarse render mesh covering the stroke's flesh: a ribbon of quads along
/// the skeleton whose cross-section at each sample spans the flesh vertices
/// near it (skeletal coordinates) plus the margin. The ink comes from the
/// painting through the texture coordinates, so the ribbon draws the same
/// ink as the fine flesh mesh with a few triangles per stroke instead of
/// hundreds (rasterizer set-up dominates on CPU GL). width, height: the
/// painting's size, for the texture coordinates (x / width, y / height).
StrokeFlesh ribbon_flesh(const SkeletalStroke& stroke, int width, int height,
                         const RibbonOptions& options = {});

/// The stroke as painted, at full ink.
StrokeMesh painted_mesh(const SkeletalStroke& stroke);

/// A flesh (e.g. the stroke's ribbon_flesh) as painted, at full ink.
StrokeMesh painted_mesh(const StrokeFlesh& flesh);

}  // namespace inkflow
