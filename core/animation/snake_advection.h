// Advecting a stroke's control points along the flow field (TVCG 2016 Eq. 2):
// the end (head) control point moves with the field, e_n = e_{n-1} + U(e_{n-1}) dt,
// and every other control point takes its successor's previous place, so the
// stroke slides along the flow like a snake and keeps its shape along it.
#pragma once

#include "core/field/flow_grid.h"
#include "core/geometry.h"

namespace inkflow {

/// Orders points so the last one (the head) is downstream: reverses them when
/// the field along them runs from the last towards the first.
Polyline orient_downstream(const Polyline& points, const FlowGrid& field);

/// One step of Eq. 2 with the head moving `step` painting pixels along the
/// field direction (dt = step / |U|; no move where the field is 0).
/// points: control points, head last (painting pixels). Returns the moved points.
Polyline advect_snake(const Polyline& points, const FlowGrid& field, double step);

/// A fraction t in [0, 1) of the step above: every point moves the fraction t
/// of the way to its position after the step (for drawing between steps).
Polyline advect_snake_partial(const Polyline& points, const FlowGrid& field, double step, double t);

}  // namespace inkflow
