#include "stroke_extraction/extract_strokes.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow {

nlohmann::json ExtractOptions::to_json() const {
  return {{"density",
           {{"block", density.block},
            {"paper_percentile", density.paper_percentile},
            {"paper_tolerance", density.paper_tolerance},
            {"denoise_sigma", density.denoise_sigma}}},
          {"segmentation",
           {{"low", segmentation.low},
            {"high", segmentation.high},
            {"smooth_sigma", segmentation.smooth_sigma},
            {"min_area", segmentation.min_area},
            {"max_hole_area", segmentation.max_hole_area}}},
          {"masses",
           {{"max_stroke_width", masses.max_stroke_width},
            {"min_mass_area", masses.min_mass_area},
            {"margin", masses.margin},
            {"wash_elongation", masses.wash_elongation},
            {"max_wash_width", masses.max_wash_width}}},
          {"graph",
           {{"spur_factor", graph.spur_factor},
            {"spur_min", graph.spur_min},
            {"merge_factor", graph.merge_factor}}},
          {"tracing",
           {{"max_turn_deg", tracing.max_turn_deg},
            {"gap_factor", tracing.gap_factor},
            {"gap_min", tracing.gap_min},
            {"gap_max_angle_deg", tracing.gap_max_angle_deg},
            {"direction_length", tracing.direction_length},
            {"max_ink_ratio", tracing.max_ink_ratio},
            {"ink_weight", tracing.ink_weight}}},
          {"wash", {{"bin", wash.bin}, {"smoothing", wash.smoothing}}},
          {"profile",
           {{"smoothing", profile.smoothing},
            {"max_shift", profile.max_shift},
            {"dip_tolerance", profile.dip_tolerance},
            {"width_median", profile.width_median},
            {"extend_ends", profile.extend_ends},
            {"spacing", profile.spacing}}},
          {"fit",
           {{"t_stroke", fit.t_stroke},
            {"rdp_epsilon", fit.rdp_epsilon},
            {"flow_control_points", fit.flow_control_points},
            {"oscillation_deadband", fit.oscillation_deadband}}},
          {"water", water.to_json()},
          {"min_stroke_length", min_stroke_length},
          {"min_aspect", min_aspect}};
}

namespace {
/// json_take from j[section] (or from j itself when section is null).
template <class T>
void take(const nlohmann::json& j, const char* section, const char* key, T& target) {
  if (!section) return json_take(j, key, target);
  if (j.contains(section)) json_take(j.at(section), key, target);
}
}  // namespace

ExtractOptions ExtractOptions::with_json(const nlohmann::json& j, const std::string& source) const {
  ExtractOptions o = *this;
  take(j, "density", "block", o.density.block);
  take(j, "density", "paper_percentile", o.density.paper_percentile);
  take(j, "density", "paper_tolerance", o.density.paper_tolerance);
  take(j, "density", "denoise_sigma", o.density.denoise_sigma);
  take(j, "segmentation", "low", o.segmentation.low);
  take(j, "segmentation", "high", o.segmentation.high);
  take(j, "segmentation", "smooth_sigma", o.segmentation.smooth_sigma);
  take(j, "segmentation", "min_area", o.segmentation.min_area);
  take(j, "segmentation", "max_hole_area", o.segmentation.max_hole_area);
  take(j, "masses", "max_stroke_width", o.masses.max_stroke_width);
  take(j, "masses", "min_mass_area", o.masses.min_mass_area);
  take(j, "masses", "margin", o.masses.margin);
  take(j, "masses", "wash_elongation", o.masses.wash_elongation);
  take(j, "masses", "max_wash_width", o.masses.max_wash_width);
  take(j, "graph", "spur_factor", o.graph.spur_factor);
  take(j, "graph", "spur_min", o.graph.spur_min);
  take(j, "graph", "merge_factor", o.graph.merge_factor);
  take(j, "tracing", "max_turn_deg", o.tracing.max_turn_deg);
  take(j, "tracing", "gap_factor", o.tracing.gap_factor);
  take(j, "tracing", "gap_min", o.tracing.gap_min);
  take(j, "tracing", "gap_max_angle_deg", o.tracing.gap_max_angle_deg);
  take(j, "tracing", "direction_length", o.tracing.direction_length);
  take(j, "tracing", "max_ink_ratio", o.tracing.max_ink_ratio);
  take(j, "tracing", "ink_weight", o.tracing.ink_weight);
  take(j, "wash", "bin", o.wash.bin);
  take(j, "wash", "smoothing", o.wash.smoothing);
  take(j, "profile", "smoothing", o.profile.smoothing);
  take(j, "profile", "max_shift", o.profile.max_shift);
  take(j, "profile", "dip_tolerance", o.profile.dip_tolerance);
  take(j, "profile", "width_median", o.profile.width_median);
  take(j, "profile", "extend_ends", o.profile.extend_ends);
  take(j, "profile", "spacing", o.profile.spacing);
  take(j, "fit", "t_stroke", o.fit.t_stroke);
  take(j, "fit", "rdp_epsilon", o.fit.rdp_epsilon);
  take(j, "fit", "flow_control_points", o.fit.flow_control_points);
  take(j, "fit", "oscillation_deadband", o.fit.oscillation_deadband);
  if (j.contains("water")) o.water = o.water.with_json(j.at("water"), source);
  take(j, nullptr, "min_stroke_length", o.min_stroke_length);
  take(j, nullptr, "min_aspect", o.min_aspect);
  auto positive = [&](double v, const char* key) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(source + ": " + key, "must be positive");
  };
  positive(o.masses.max_stroke_width, "masses.max_stroke_width");
  positive(o.fit.t_stroke, "fit.t_stroke");
  positive(o.density.block, "density.block");
  positive(o.profile.spacing, "profile.spacing");
  positive(o.wash.bin, "wash.bin");
  if (o.fit.flow_control_points < 4)
    throw InputError(source + ": fit.flow_control_points", "must be at least 4");
  if (!(o.segmentation.low >= 0 && o.segmentation.low < 1))
    throw InputError(source + ": segmentation.low", "must lie in [0, 1)");
  if (!(o.segmentation.high >= 0 && o.segmentation.high < 1))
    throw InputError(source + ": segmentation.high", "must lie in [0, 1)");
  return o;
}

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
