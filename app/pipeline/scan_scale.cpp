#include "app/pipeline/scan_scale.h"

#include <opencv2/core.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "core/error.h"

namespace inkflow::pipeline {
namespace {

/// The area the water strokes cover: sum of length x mean width, px^2.
double water_stroke_area(const StrokeSet& set) {
  double area = 0;
  for (const SkeletalStroke& s : set.strokes)
    if (s.water) area += s.length * s.mean_width;
  return area;
}

/// The water's segmented ink, px^2.
double water_ink_area(const StrokeWater& w) {
  return cv::countNonZero(w.ink & w.water);
}

}  // namespace

ScanScaleChoice choose_scan_scale(const Project& project, const std::string& project_path,
                                  const cv::Mat& painting, const FlowRegions& regions,
                                  const ExtractOptions& base, ProgressSink& progress,
                                  const ScanScaleOptions& o) {
  INKFLOW_CHECK(!o.candidates.empty() && o.candidates.front() == 1.0);
  INKFLOW_CHECK(project.strokes.empty());
  const auto at_scale = [&](double scale) {
    ExtractOptions eo = base;
    eo.scale = scale;
    return strokes_and_water(project, project_path, painting, regions, eo, progress);
  };
  ScanScaleChoice out;
  StrokeWater top;  // the climb's highest so far (scale 1's is out.result)
  std::size_t best = 0;
  for (std::size_t i = 0; i < o.candidates.size(); ++i) {
    StrokeWater w = at_scale(o.candidates[i]);
    const double area = water_stroke_area(w.strokes);
    out.stroke_area.push_back(area);
    if (i == 0) {
      out.ink_area = water_ink_area(w);
      out.cover = out.ink_area > 0 ? area / out.ink_area : 0;
      out.area = area;
      out.result = std::move(w);
      // Water drawn as a texture or left blank: its strokes say nothing of
      // the finer scales. (A line drawing scanned coarse reads so too: below.)
      if (out.cover < o.min_cover) break;
      continue;
    }
    // Up while the strokes cover more: past the scan's scale the lines are
    // too thin and short for the lengths and fewer are told water.
    if (area <= out.stroke_area[i - 1]) break;
    best = i;
    top = std::move(w);
  }
  if (best > 0 && out.cover >= o.min_cover &&
      out.stroke_area[best] >= o.min_gain * out.stroke_area[0]) {
    out.scale = o.candidates[best];
    out.area = out.stroke_area[best];
    out.result = std::move(top);
    return out;
  }
  // A coarser scan: the lengths a little too long for it. (Water where scale
  // 1 tells no water stroke, blank or a net moved as a texture, has nothing
  // to grow: it keeps scale 1 without the extractions.)
  if (out.stroke_area[0] <= 0) return out;
  for (double s : o.below) {
    INKFLOW_CHECK(s > 0 && s < 1);
    StrokeWater w = at_scale(s);
    const double area = water_stroke_area(w.strokes);
    out.below_area.push_back(area);
    // Lines at this scale: the water strokes cover min_cover of the water's
    // ink here (a net's or a blank river's few strokes do not).
    const double ink = water_ink_area(w);
    const bool lines = ink > 0 && area >= o.min_cover * ink;
    if (lines && area >= o.min_gain_below * out.stroke_area[0] && area > out.area) {
      out.scale = s;
      out.area = area;
      out.result = std::move(w);
    }
  }
  return out;
}

}  // namespace inkflow::pipeline
