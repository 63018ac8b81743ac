// Scoring a flow field against a synthetic painting's known flow (issue 3):
// mean angle over water cells, near rocks (within 2.5 rock radii) and near the
// whirl (within 4 core radii).
#pragma once

#include <opencv2/core.hpp>

#include "core/field/flow_grid.h"
#include "core/synth/synthetic_painting.h"

namespace inkflow {

struct FieldScore {
  double water_deg = 0;  ///< mean angle over water cells
  double rocks_deg = 0;  ///< within 2.5 rock radii of a rock centre (outside the rock)
  double whirl_deg = 0;  ///< within 4 core radii of the whirl centre
  /// In the lee between the whirl and the rock nearest it (within one core
  /// radius of the segment joining their centres, outside the rock and the core).
  double lee_deg = 0;
  int water_cells = 0, rock_cells = 0, whirl_cells = 0, lee_cells = 0;
};

/// obstacle_mask: the painting's true obstacles (CV_8UC1); cells whose centre
/// lies on one are not water.
FieldScore score_field(const FlowGrid& field, const SyntheticFlow& truth,
                       const cv::Mat& obstacle_mask);

/// The uniform field V_global over the same grid (the baseline).
FlowGrid uniform_field(const FlowGrid& like, const Vec2& direction);

}  // namespace inkflow
