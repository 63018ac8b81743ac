// Scoring extracted strokes against the synthetic generator's truth.
// A true stroke is recovered when one extracted stroke covers >= 70% of its
// centreline (within 3 px + half its width) and lies >= 50% on it; an extracted
// stroke is correct when >= 70% of its skeleton lies on one true stroke.
#pragma once

#include <vector>

#include "core/stroke.h"
#include "core/synth/synthetic_painting.h"

namespace inkflow::testing {

struct ExtractionScore {
  int true_strokes = 0;
  int extracted = 0;
  int recovered = 0;
  int correct = 0;
  double precision = 0, recall = 0, f1 = 0;
  double centreline_error = 0;  ///< mean distance of matched skeleton points to the truth, pixels
  double width_error = 0;       ///< mean |extracted width - true width| at matched points, pixels
  double width_bias = 0;        ///< mean (extracted width - true width), pixels
};

ExtractionScore score_extraction(const std::vector<SynthStroke>& truth,
                                 const std::vector<SkeletalStroke>& found);

}  // namespace inkflow::testing
