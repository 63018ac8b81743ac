#include "stroke_extraction/extract_strokes.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow {

StrokeSet extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                          const ExtractOptions& o, ProgressSink* progress) {
  INKFLOW_CHECK(!painting.empty());
  NullProgress null_progress;
  ProgressSink& prog = progress ? *progress : null_progress;
  const int W = painting.cols, H = painting.rows;
  validate_regions(regions, W, H);
  StrokeSet set;
  set.image_width = W;
  set.image_height = H;
  set.regions = regions.rects;
  set.polygons = regions.polygons;
  set.params = o.to_json();
  prog.report("extract", 0.0);
  const cv::Mat full_region = region_mask(regions, W, H);
  cv::Rect roi = cv::boundingRect(full_region);
  if (roi.empty()) return set;
  // Work in a crop around the regions (with context for the background).
  const int pad = o.density.block;
  cv::Rect work(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad);
  work &= cv::Rect(0, 0, W, H);
  const cv::Mat crop = painting(work);
  const cv::Mat region = full_region(work);
  InkDensity ink = compute_ink_density(crop, o.density);
  ink.density.setTo(0.f, region == 0);  // nothing outside the flow regions is profiled
  prog.report("extract", 0.15);
  InkSegmentation seg = segment_ink(ink.density, ink.noise, o.segmentation);
  seg.mask &= region;
  set.params["segmentation"]["low_used"] = seg.low;
  set.params["segmentation"]["high_used"] = seg.high;
  const InkMasses masses = find_ink_masses(seg.mask, o.masses, region);
  set.params["masses"]["wash_strokes_found"] = masses.wash_bands.size();
  for (auto m : masses.masses) {
    for (auto& p : m.outline) p += Vec2(work.x, work.y);
    m.bounds.x += work.x;
    m.bounds.y += work.y;
    set.obstacles.push_back(std::move(m));
  }
  prog.report("extract", 0.3);
  cv::Mat dist;
  cv::distanceTransform(masses.stroke_mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
  const SkeletonGraph graph = build_skeleton_graph(masses.stroke_mask, dist, o.graph);
  prog.report("extract", 0.55);
  const auto chains = trace_strokes(graph, ink.density, dist, o.tracing);
  prog.report("extract", 0.65);
  int id = 0;
  for (const auto& band : masses.wash_bands) {
    StrokeProfile prof = fit_wash_stroke(band, ink.density, o.wash);
    if (prof.centre.size() < 2) continue;
    for (auto& p : prof.centre) p += Vec2(work.x, work.y);
    SkeletalStroke s =
        fit_skeletal_stroke(prof.centre, prof.width, prof.ink, prof.dry_brush_ratio, W, H, o.fit);
    s.id = id++;
    set.strokes.push_back(std::move(s));
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    if ((c & 63) == 0)
      prog.report("extract", 0.65 + 0.35 * c / std::max<std::size_t>(1, chains.size()));
    const auto& chain = chains[c];
    if (polyline_length(chain) < 0.5 * o.min_stroke_length) continue;
    StrokeProfile prof = refine_stroke_profile(chain, ink.density, dist, o.profile);
    if (prof.centre.size() < 2) continue;
    const double len = polyline_length(prof.centre);
    double wmean = 0;
    for (double w : prof.width) wmean += w;
    wmean /= prof.width.size();
    if (len < o.min_stroke_length || len < o.min_aspect * wmean) continue;
    for (auto& p : prof.centre) p += Vec2(work.x, work.y);
    SkeletalStroke s =
        fit_skeletal_stroke(prof.centre, prof.width, prof.ink, prof.dry_brush_ratio, W, H, o.fit);
    s.id = id++;
    set.strokes.push_back(std::move(s));
  }
  prog.report("extract", 1.0);
  return set;
}

}  // namespace inkflow
