#include "stroke_extraction/extract_strokes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow {

cv::Rect extraction_area(cv::Size size, const FlowRegions& regions, const ExtractOptions& o) {
  cv::Rect roi(0, 0, size.width, size.height);
  if (!regions.rects.empty() || !regions.polygons.empty()) {
    // The bounding box of the rectangles and polygons (validated elsewhere).
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    auto add = [&](double x, double y) {
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    };
    for (const Rect& r : regions.rects)
      add(r.x, r.y), add(static_cast<double>(r.x) + r.width, static_cast<double>(r.y) + r.height);
    for (const Polyline& p : regions.polygons)
      for (const Vec2& q : p) add(q.x, q.y);
    const double pad = o.effective().density.block;
    x0 = std::clamp(std::floor(x0 - pad), 0.0, static_cast<double>(size.width));
    y0 = std::clamp(std::floor(y0 - pad), 0.0, static_cast<double>(size.height));
    x1 = std::clamp(std::ceil(x1 + pad), 0.0, static_cast<double>(size.width));
    y1 = std::clamp(std::ceil(y1 + pad), 0.0, static_cast<double>(size.height));
    roi = cv::Rect(static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0),
                   static_cast<int>(y1 - y0));
  }
  return roi;
}

void check_extraction_size(cv::Size size, const FlowRegions& regions, const ExtractOptions& o,
                           const std::string& source) {
  const cv::Rect a = extraction_area(size, regions, o);
  const double mpx = static_cast<double>(a.width) * a.height / 1e6;
  if (mpx <= o.max_megapixels) return;
  char text[512];
  std::snprintf(text, sizeof text,
                "the area to analyse is %d x %d px (%.0f Mpx, about %.1f GB of memory), more "
                "than extraction.max_megapixels (%g Mpx). Give a --region or --polygon round the "
                "water whose bounding box is at most %g Mpx, scale the scan down, or raise "
                "the limit (extract --max-megapixels, or max_megapixels in a project's "
                "\"extraction\" options) on a machine with the memory",
                a.width, a.height, mpx, mpx * 0.09, o.max_megapixels, o.max_megapixels);
  throw InputError(source, text);
}

StrokeSet extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                          const ExtractOptions& given, ProgressSink* progress) {
  const ExtractOptions o = given.effective();
  INKFLOW_CHECK(!painting.empty());
  NullProgress null_progress;
  ProgressSink& prog = progress ? *progress : null_progress;
  const int W = painting.cols, H = painting.rows;
  validate_regions(regions, W, H);
  // The library's own guard; the commands check first, naming the file.
  check_extraction_size(painting.size(), regions, o, "painting");
  StrokeSet set;
  set.image_width = W;
  set.image_height = H;
  set.regions = regions.rects;
  set.polygons = regions.polygons;
  set.params = given.to_json();  // as given: scale and the lengths it multiplies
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
  // The scan's levels: a pale reproduction's density raised to the one the
  // thresholds suit (not read where the gain is off: darkest_ink 0).
  const double darkest =
      o.density.contrast_reference > 0 ? scan_darkest_ink(painting, o.density) : 0.0;
  const double gain = contrast_gain(darkest, o.density);
  set.params["density"]["noise"] = ink.noise;
  set.params["density"]["darkest_ink"] = darkest;
  set.params["density"]["gain_used"] = gain;
  apply_contrast_gain(ink, gain);
  ink.density.setTo(0.f, region == 0);  // nothing outside the flow regions is profiled
  prog.report("extract", 0.15);
  InkSegmentation seg = segment_ink(ink.density, ink.noise, o.segmentation);
  seg.mask &= region;
  set.params["segmentation"]["low_used"] = seg.low;
  set.params["segmentation"]["high_used"] = seg.high;
  const InkMasses masses = find_ink_masses(seg.mask, o.masses, region, ink.density);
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
    const Polyline& chain = chains[c].line;
    if (polyline_length(chain) < 0.5 * o.min_stroke_length) continue;
    const StrokeProfile whole = refine_stroke_profile(chain, ink.density, dist, o.profile);
    if (whole.centre.size() < 2) continue;
    // (Two strokes laid tip to tip are one trace: cut where the second begins.)
    for (StrokeProfile& prof : split_at_steps(whole, o.profile.spacing, o.split)) {
      const double len = polyline_length(prof.centre);
      double wmean = 0;
      for (double w : prof.width) wmean += w;
      wmean /= prof.width.size();
      if (len < o.min_stroke_length || len < o.min_aspect * wmean) continue;
      for (auto& p : prof.centre) p += Vec2(work.x, work.y);
      SkeletalStroke s =
          fit_skeletal_stroke(prof.centre, prof.width, prof.ink, prof.dry_brush_ratio, W, H, o.fit);
      s.id = id++;
      s.net_arc = chains[c].net_arc;
      set.strokes.push_back(std::move(s));
    }
  }
  prog.report("extract", 1.0);
  return set;
}

}  // namespace inkflow
