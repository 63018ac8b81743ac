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
  {
    StrokeWater w = at_scale(1.0);
    out.area = water_stroke_area(w.strokes);
    out.stroke_area.push_back(out.area);
    out.ink_area = water_ink_area(w);
    out.cover = out.ink_area > 0 ? out.area / out.ink_area : 0;
    out.ink_fraction = w.ink_fraction;
    out.painted_near_strokes = w.painted_near_strokes;
    out.result = std::move(w);
  }
  // Water where scale 1 tells no water stroke, blank or a net moved as a
  // texture, has nothing to grow: it keeps scale 1 without more extractions,
  // unless it is told blank but holds some ink (blank_probe_ink, not more
  // than blank_probe_max_ink: much ink told blank is a marsh's strata). Then a scan so
  // fine that the lake's bands are ink masses at scale 1 is looked at once
  // more at blank_probe_scale: where the water is told painted there and its
  // strokes cover min_cover of its ink (lines) the climb goes on from there.
  if (out.area <= 0) {
    std::size_t probe = 0;
    for (std::size_t i = 1; i < o.candidates.size(); ++i)
      if (o.candidates[i] == o.blank_probe_scale) probe = i;
    const double max_ink =
        o.blank_probe_max_ink < 0 ? base.water.strata_ink : o.blank_probe_max_ink;
    if (probe == 0 || o.blank_probe_ink <= 0 || out.result.painted ||
        out.ink_fraction <= o.blank_probe_ink || out.ink_fraction > max_ink)
      return out;
    StrokeWater w = at_scale(o.candidates[probe]);
    const double area = water_stroke_area(w.strokes);
    const double ink = water_ink_area(w);
    out.probe_area = area;
    out.probe_cover = ink > 0 ? area / ink : 0;
    if (!w.painted || area <= 0 || out.probe_cover < o.min_cover) return out;
    out.scale = o.candidates[probe];
    out.area = area;
    out.result = std::move(w);
    for (std::size_t i = probe + 1; i < o.candidates.size(); ++i) {
      StrokeWater up = at_scale(o.candidates[i]);
      const double a = water_stroke_area(up.strokes);
      const double up_ink = water_ink_area(up);
      const double c = up_ink > 0 ? a / up_ink : 0;
      if (a <= out.area || c < o.min_cover) break;
      out.scale = o.candidates[i];
      out.area = a;
      out.result = std::move(up);
    }
    return out;
  }
  // Nor has a net too faint to split: the lines on it are strata. (Water
  // told painted only by the net round its strokes is lines on paper, not a
  // net: a wide rectangle's bare river dilutes its ink.)
  const double faint_net_ink = o.faint_net_ink < 0 ? base.water.strata_ink : o.faint_net_ink;
  if (faint_net_ink > 0 && out.ink_fraction <= faint_net_ink && !out.painted_near_strokes)
    return out;
  // The share of the water's segmented ink a scale's water strokes cover;
  // at min_cover or more they are lines (a net's or a blank river's few
  // strokes are not).
  const auto cover_of = [&](double area, const StrokeWater& w) {
    const double ink = water_ink_area(w);
    return ink > 0 ? area / ink : 0.0;
  };
  // Up while the strokes cover more: past the scan's scale the lines are too
  // thin and short for the lengths and fewer are told water. Where scale 1's
  // strokes are lines, that is the climb. Where they are not, the scan may be
  // so fine that at scale 1 the wide bands become ink masses (Lan Ying's
  // lake at 3 times: 0.38 of the water's ink at scale 1), or the water a net
  // whose strokes grow with the lengths too, its meshes merging into blobs.
  // There each step must also explain more of the water's ink, at least
  // min_cover of it, and the climb must take two steps: Lan Ying at 3 times
  // read 0.38, 0.62, 0.77, 0.92 of its ink at 1, 1.5, 2, 3; Wang Ximeng's
  // lake re-levelled 0.98 x, 255 x^1.3 or mirrored 0.20-0.32 at 1.5 (241,
  // 1949, 3173, 17482 px^2 of strokes at 1, 1.5, 2, 3), and flattened to
  // 0.3 + 0.7 x 0.39, 0.54, 0.46 at 1, 1.5, 2.
  const bool lined = out.cover >= o.min_cover;
  StrokeWater top;
  std::size_t best = 0;
  double cover = out.cover;
  for (std::size_t i = 1; i < o.candidates.size(); ++i) {
    StrokeWater w = at_scale(o.candidates[i]);
    const double area = water_stroke_area(w.strokes);
    out.stroke_area.push_back(area);
    if (area <= out.stroke_area[i - 1]) break;
    if (!lined) {
      const double c = cover_of(area, w);
      if (c <= cover || c < o.min_cover) break;
      cover = c;
    }
    best = i;
    top = std::move(w);
  }
  if (best >= (lined ? 1u : 2u) && out.stroke_area[best] >= o.min_gain * out.area) {
    out.scale = o.candidates[best];
    out.area = out.stroke_area[best];
    out.result = std::move(top);
    return out;
  }
  // A coarser scan: the lengths a little too long for it.
  for (double s : o.below) {
    INKFLOW_CHECK(s > 0 && s < 1);
    StrokeWater w = at_scale(s);
    const double area = water_stroke_area(w.strokes);
    out.below_area.push_back(area);
    const bool lines = cover_of(area, w) >= o.min_cover;
    if (lines && area >= o.min_gain_below * out.stroke_area[0] && area > out.area) {
      out.scale = s;
      out.area = area;
      out.result = std::move(w);
    }
  }
  return out;
}

}  // namespace inkflow::pipeline
