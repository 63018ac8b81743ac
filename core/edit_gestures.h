// Mouse gestures to field edits (issue 17; TVCG 2016 Sec. 5.1–5.2, where the
// user shapes the flow with scribbles and places whirls): a drag becomes a
// scribble whose direction is the drag's tangent and whose speed comes from
// the drag's speed; a click and a drag become a whirl or radiant centre
// whose radius is the drag's reach and whose spin is the way the drag turns.
#pragma once

#include <optional>
#include <vector>

#include "core/field/circulating_regions.h"
#include "core/field/stable_fluids.h"
#include "core/geometry.h"

namespace inkflow {

/// One sample of a drag: where the pointer was (painting pixels, origin
/// top-left, y down) and when (seconds).
struct DragSample {
  Vec2 position;
  double time = 0;
};

struct ScribbleGestureOptions {
  double radius = 12;  ///< the scribble's reach, painting pixels
  /// Painting pixels per frame of the scribble per painting pixel per
  /// second of the drag: 1/60 makes a drag of 60 px/s a scribble of 1 px/frame.
  double speed_per_drag = 1.0 / 60;
  double min_speed = 0.1;  ///< px/frame
  double max_speed = 8;    ///< px/frame (a CFL-style cap: a cell a frame at 256² over 2000 px)
  double simplify = 1.0;   ///< Ramer–Douglas–Peucker tolerance of the path, painting pixels
};

/// The scribble a drag draws, or nothing when the drag is shorter than 2 px
/// (a click). Its path is the drag's samples simplified (cv::approxPolyDP);
/// its speed is the drag's length over its duration times speed_per_drag,
/// clamped to [min_speed, max_speed] (max_speed when the drag took no time).
std::optional<Scribble> scribble_from_drag(const std::vector<DragSample>& drag,
                                           const ScribbleGestureOptions& options = {});

/// The whirl (or radiant centre) of a click at centre and a drag from there
/// (painting pixels): its radius is the farthest the drag reaches from the
/// centre, at least min_radius; its spin is the sense the drag turns round
/// the centre (+1 clockwise on screen, y down) when it sweeps at least 20
/// degrees, else default_spin. radiant: a radiant centre (ripples spreading
/// out; spin unused).
CirculatingRegion whirl_from_drag(const Vec2& centre, const Polyline& drag, int default_spin,
                                  bool radiant, double min_radius = 8);

}  // namespace inkflow
