// Skeletal-stroke deformation (Hsu et al., used by TVCG 2016 Sec. 4.2/5.5):
// points carry skeletal coordinates (s, t) — arc length along a curve and
// signed offset across it — and are re-placed along a moved curve.
#pragma once

#include <vector>

#include "core/geometry.h"
#include "core/stroke.h"

namespace inkflow {

/// Skeletal coordinates (s, t) of points relative to curve (>= 2 points):
/// s = arc length of the nearest point of the curve from its first point,
/// t = signed offset, positive along perp(tangent) (painting pixels).
std::vector<Vec2> skeletal_coordinates(const std::vector<Vec2>& points, const Polyline& curve);

/// Places points with skeletal coordinates along curve (>= 2 points):
/// curve(s) + t * perp(tangent(s)); s beyond the ends extrapolates along the
/// end tangents.
std::vector<Vec2> deform_along(const std::vector<Vec2>& skeletal, const Polyline& curve);

/// Re-deforms a flesh mesh along a (moved) skeleton (its vertices' skeletal
/// coordinates are relative to the stroke's skeleton).
inline std::vector<Vec2> deform_flesh(const StrokeFlesh& flesh, const Polyline& skeleton) {
  return deform_along(flesh.skeletal, skeleton);
}

}  // namespace inkflow
