// The project file's "animation" section (TVCG 2016 Sec. 4.4, 5.4–5.6): every
// parameter of the animation stage in one options struct with its schema.
#pragma once

#include "core/animation/boat_wake.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_timeline.h"
#include "core/animation/texture_flow.h"
#include "core/options_schema.h"

namespace inkflow {

struct AnimationOptions {
  PatternGroupOptions groups;  ///< stroke pattern groups (Sec. 4.4)
  TimelineOptions timeline;    ///< when and where each stroke travels (Sec. 5.4-5.6)
  BoatWakeOptions boats;       ///< the moving objects' wake (Sec. 5.1)
  TextureFlowOptions texture;  ///< the water's texture carried along the field (issue 11)

  /// The schema (core/options_schema.h).
  template <class V>
  void visit(V& v) {
    v("groups", groups, {"", {}, "stroke pattern groups (Sec. 4.4)"});
    v("timeline", timeline, {"", {}, "the strokes' timeline (Sec. 5.4-5.6)"});
    v("boats", boats, {"", {}, "the moving objects' wake (Sec. 5.1)"});
    v("texture", texture, {"", {}, "the water's moving texture (issue 11)"});
  }
};

}  // namespace inkflow
