// Moving skeletal strokes onto another painting (TVCG 2016 Sec. 6.2): a
// similarity (translation, uniform scale, rotation) applied to the stroke
// model itself — skeleton, widths, both B-spline levels, flesh mesh and its
// skeletal coordinates — so transferred strokes are re-deformed by the
// animation like extracted ones, not resampled as pixels.
#pragma once

#include <opencv2/core.hpp>

#include "core/geometry.h"
#include "core/stroke.h"

namespace inkflow {

/// p -> to + scale * R(angle) * (p - about), painting pixels (x right, y
/// down; a positive angle turns clockwise on screen).
struct Similarity {
  Vec2 about;            ///< the source point that lands on `to` (e.g. the groups' centroid)
  Vec2 to;               ///< where it lands in the target, pixels
  double scale = 1.0;    ///< > 0
  double angle_deg = 0;  ///< degrees

  Vec2 apply(const Vec2& p) const;
  /// A direction (no translation), not normalised.
  Vec2 apply_direction(const Vec2& d) const;
};

/// The stroke under t. Lengths (widths, arc lengths, B-spline knots, which
/// are arc lengths, the flesh's skeletal coordinates, the oscillation's
/// magnitude) scale by t.scale; the flesh's texture coordinates index the
/// target painting (target_size) where its vertices now lie; ink, dry-brush
/// ratio and the water flag are kept.
SkeletalStroke transform_stroke(const SkeletalStroke& stroke, const Similarity& t,
                                const cv::Size& target_size);

}  // namespace inkflow
