// The no-popping check of issue 4 on a timeline: no instance's alpha changes
// by more than 1/10 between frames, nothing appears or vanishes above 1/10.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/animation/stroke_timeline.h"

namespace inkflow::test {

/// Alpha of every instance point changes by at most 1/10 per frame; instances
/// are matched by stroke and by continuity of position, and a newly placed
/// instance starts faintly.
inline void expect_no_pops(const StrokeTimeline& tl, int frames_to_check) {
  std::vector<std::vector<StrokeInstance>> frames;
  for (int t = 0; t < frames_to_check; ++t) frames.push_back(tl.at(t));
  auto faint = [](const StrokeInstance& in) {
    for (double a : in.alpha)
      if (a > 0.1 + 1e-9) return false;
    return true;
  };
  // The largest alpha change to the best matching instance of the same stroke
  // within 5 px in the other frame (instances may pass over each other).
  auto best_match = [](const StrokeInstance& in, const std::vector<StrokeInstance>& other) {
    double best = 1e30;
    for (const auto& p : other)
      if (p.stroke == in.stroke && distance(p.skeleton[0], in.skeleton[0]) <= 5.0) {
        double d = 0;
        for (std::size_t k = 0; k < in.alpha.size(); ++k)
          d = std::max(d, std::abs(in.alpha[k] - p.alpha[k]));
        best = std::min(best, d);
      }
    return best;
  };
  int failures = 0;
  for (int t = 1; t < frames_to_check && failures < 5; ++t) {
    // Nothing appears or brightens, nor disappears or fades, by more than 1/10.
    for (const auto& cur : frames[t])
      if (!faint(cur) && best_match(cur, frames[t - 1]) > 0.1 + 1e-9)
        ++failures, ADD_FAILURE() << "frame " << t << ": stroke " << cur.stroke << " pops in";
    for (const auto& prev : frames[t - 1])
      if (!faint(prev) && best_match(prev, frames[t]) > 0.1 + 1e-9)
        ++failures, ADD_FAILURE() << "frame " << t << ": stroke " << prev.stroke << " pops out";
  }
}

}  // namespace inkflow::test
