#include "app/pipeline/paint_pipeline.h"

#include <algorithm>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/field/gradient_field.h"
#include "core/field/hybrid_field.h"
#include "core/field/painterly_fluid.h"
#include "core/field/region_rbf_field.h"
#include "core/image_io.h"
#include "core/painterly/bristle_brush.h"
#include "core/painterly/cleaned_sobel.h"
#include "core/random_stream.h"
#include "walkthrough/brush_renderer.h"
#include "walkthrough/headless_gl.h"

namespace inkflow::pipeline {

RegionPlan plan_regions(const cv::Mat& image, const PaintConfig& c) {
  RegionPlan out;
  const std::string where = c.file.empty() ? std::string("paint config") : c.file;
  out.base = mean_shift_regions(image, c.globals.segmentation);
  // Ids in the config are the mean-shift ids (as --init draws them); after
  // the merges each maps to the id of the region it joined.
  const int segments = out.base.count;
  std::vector<cv::Point> first(segments, cv::Point(-1, -1));
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      cv::Point& f = first[out.base.labels.at<int>(y, x)];
      if (f.x < 0) f = {x, y};
    }
  if (!c.merge.empty()) out.base = merge_regions(out.base, c.merge, where + ": merge");
  std::vector<int> now(segments);
  for (int k = 0; k < segments; ++k) now[k] = out.base.labels.at<int>(first[k]);
  out.settings.assign(out.base.count, c.defaults);
  for (std::size_t k = 0; k < c.selectors.size(); ++k) {
    const RegionSelector& s = c.selectors[k];
    if (s.ids.empty()) {
      out.overlays.push_back(static_cast<int>(k));
      continue;
    }
    for (int id : s.ids) {
      if (id >= segments)
        throw InputError(s.where, "no region " + std::to_string(id) + ": the regions are 0.." +
                                      std::to_string(segments - 1) +
                                      " (inkflow paint --init draws them)");
      out.settings[now[id]] = c.settings[k];
    }
  }
  for (int k : out.overlays) out.settings.push_back(c.settings[k]);
  return out;
}

cv::Mat overlay_regions(const RegionPlan& plan, const std::vector<cv::Mat>& masks) {
  INKFLOW_CHECK(masks.size() == plan.overlays.size());
  cv::Mat labels = plan.base.labels.clone();
  for (std::size_t j = 0; j < masks.size(); ++j)
    labels.setTo(plan.base.count + static_cast<int>(j), masks[j]);
  return labels;
}

void scale_seed_pixels(PaintConfig& c, cv::Size from, cv::Size to) {
  if (from == to || from.area() == 0) return;
  const double sx = static_cast<double>(to.width) / from.width;
  const double sy = static_cast<double>(to.height) / from.height;
  for (RegionSelector& s : c.selectors)
    for (cv::Point& p : s.seeds)
      p = {std::min(to.width - 1, static_cast<int>((p.x + 0.5) * sx)),
           std::min(to.height - 1, static_cast<int>((p.y + 0.5) * sy))};
}

cv::Mat fit_mask(const cv::Mat& mask, cv::Size size, const std::string& name) {
  if (mask.size() == size) return mask;
  // The image was scaled (--size): a mask of its shape is scaled with it.
  const double skew = std::abs(static_cast<double>(mask.cols) * size.height -
                               static_cast<double>(mask.rows) * size.width);
  if (skew > std::max(mask.cols, mask.rows) * 1.0 * std::max(size.width, size.height) / 100.0)
    throw InputError(name, "is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                               ", the image is " + std::to_string(size.width) + "x" +
                               std::to_string(size.height));
  cv::Mat out;
  cv::resize(mask, out, size, 0, 0, cv::INTER_NEAREST);
  return out;
}

cv::Mat overlay_mask(const RegionSelector& s, const cv::Mat& cleaned, const cv::Mat& mask_image) {
  cv::Mat mask;
  if (!s.seeds.empty()) {
    mask = grow_region(cleaned, s.seeds, s.g, s.where);
  } else {
    mask =
        fit_mask(mask_image.empty() ? read_image_gray(s.mask) : mask_image, cleaned.size(), s.mask);
    mask = mask != 0;
  }
  return mask;
}

PaintRegions paint_regions(const cv::Mat& image, const PaintConfig& c) {
  PaintRegions out;
  const RegionPlan plan = plan_regions(image, c);
  out.cleaned = cleaned_sobel(image, c.globals.edges);
  std::vector<cv::Mat> masks;
  for (int k : plan.overlays) {
    masks.push_back(overlay_mask(c.selectors[k], out.cleaned));
    if (cv::countNonZero(masks.back()) == 0)
      throw InputError(c.selectors[k].where, "the region is empty");
  }
  out.labels.labels = overlay_regions(plan, masks);
  out.labels.count = static_cast<int>(plan.settings.size());
  out.settings = plan.settings;
  out.base_count = plan.base.count;
  out.overlays = plan.overlays;
  return out;
}

FieldGrid region_grid(const cv::Mat& mask, double cell) {
  const cv::Rect inner = cv::boundingRect(mask);
  INKFLOW_CHECK(inner.area() > 0);
  const int pad = static_cast<int>(2 * cell);
  const cv::Rect box =
      cv::Rect(inner.x - pad, inner.y - pad, inner.width + 2 * pad, inner.height + 2 * pad) &
      cv::Rect(0, 0, mask.cols, mask.rows);
  FieldGrid g;
  g.nx = std::max(2, static_cast<int>(std::lround(box.width / cell)));
  g.ny = std::max(2, static_cast<int>(std::lround(box.height / cell)));
  g.box = Rect{box.x, box.y, box.width, box.height};
  return g;
}

FieldGrid image_grid(cv::Size size, double cell) {
  FieldGrid g;
  g.nx = std::max(2, static_cast<int>(std::lround(size.width / cell)));
  g.ny = std::max(2, static_cast<int>(std::lround(size.height / cell)));
  g.box = Rect{0, 0, size.width, size.height};
  return g;
}

bool is_fluid_kind(const std::string& field) {
  return field == "fluid" || field == "vortex" || field == "hybrid";
}

FlowGrid region_rbf_or_gradient(const cv::Mat& image, const cv::Mat& mask, const FieldGrid& g,
                                const RegionPaint& s) {
  try {
    return region_rbf_field(mask, g.nx, g.ny, g.box, s.rbf);
  } catch (const ProcessingError&) {
    return gradient_normal_field(image, g.nx, g.ny, g.box);  // a sliver: no border to follow
  }
}

FlowGrid region_field(const cv::Mat& image, const cv::Mat& mask, const RegionPaint& s, double cell,
                      std::uint64_t seed) {
  const FieldGrid g = region_grid(mask, cell);
  const int nx = g.nx, ny = g.ny;
  const Rect& r = g.box;
  PainterlyFluidOptions fo = s.fluid;
  fo.seed = stream_key(seed, fo.seed);
  if (s.field == "constant") return constant_field(nx, ny, r, s.angle_deg);
  if (s.field == "gradient") return gradient_normal_field(image, nx, ny, r);
  if (s.field == "rbf") return region_rbf_or_gradient(image, mask, g, s);
  if (s.field == "fluid") return painterly_fluid_field(mask, nx, ny, r, fo);
  if (s.field == "vortex") {
    VortexOptions vo = s.vortex;
    vo.seed = stream_key(seed, vo.seed);
    return painterly_fluid_field(mask, nx, ny, r, fo, nullptr, &vo);
  }
  INKFLOW_CHECK(s.field == "hybrid");
  const FlowGrid t = region_rbf_or_gradient(image, mask, g, s);
  const FlowGrid v = painterly_fluid_field(mask, nx, ny, r, fo, &t);
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
  return hybrid_field(t, v, dist, s.hybrid);
}

std::vector<BrushStroke> place_all_strokes(const cv::Mat& image, const cv::Mat& labels,
                                           const std::vector<FlowGrid>& fields,
                                           const cv::Mat& cleaned,
                                           const std::vector<StrokeStyle>& styles,
                                           std::uint64_t seed) {
  const int n = static_cast<int>(fields.size());
  INKFLOW_CHECK(styles.size() == fields.size());
  std::vector<std::vector<BrushStroke>> per(n);
  cv::parallel_for_(
      cv::Range(0, n),
      [&](const cv::Range& range) {
        for (int k = range.start; k < range.end; ++k) {
          if (fields[k].size() == 0) continue;
          per[k] = place_strokes(image, labels, k, fields[k], cleaned, styles[k],
                                 stream_key(seed, 0x7061696eULL /* "pain" */));
        }
      },
      n);
  std::vector<BrushStroke> strokes;
  for (auto& st : per) strokes.insert(strokes.end(), st.begin(), st.end());
  // A seeded drawing order (no region painted wholly over another).
  RandomStream rng(stream_key(seed, 0x6f726472ULL /* "ordr" */));
  for (std::size_t k = strokes.size(); k > 1; --k)
    std::swap(strokes[k - 1],
              strokes[static_cast<std::size_t>(rng.integer(0, static_cast<int>(k) - 1))]);
  return strokes;
}

PaintResult paint_image(const cv::Mat& image, const PaintConfig& c,
                        std::optional<std::uint64_t> seed_override, ProgressSink& progress,
                        bool measure_coverage) {
  INKFLOW_CHECK(image.type() == CV_8UC3);
  const std::uint64_t seed = seed_override ? *seed_override : c.globals.seed;
  PaintResult out;
  progress.report("regions", 0.0);
  out.regions = paint_regions(image, c);
  progress.report("regions", 1.0);
  const cv::Mat& cleaned = out.regions.cleaned;
  const int n = out.regions.labels.count;
  // Regions are independent: their fields in parallel (each region's random
  // choices come from its own stream, so the result does not depend on the
  // threads).
  out.fields.assign(n, FlowGrid());
  progress.report("fields and strokes", 0.0);
  cv::parallel_for_(
      cv::Range(0, n),
      [&](const cv::Range& range) {
        for (int k = range.start; k < range.end; ++k) {
          const cv::Mat mask = out.regions.labels.labels == k;
          if (cv::countNonZero(mask) == 0) continue;
          out.fields[k] = region_field(image, mask, out.regions.settings[k], c.globals.cell,
                                       stream_key(seed, k));
        }
      },
      n);
  std::vector<StrokeStyle> styles;
  for (const RegionPaint& s : out.regions.settings) styles.push_back(s.strokes);
  out.strokes =
      place_all_strokes(image, out.regions.labels.labels, out.fields, cleaned, styles, seed);
  progress.report("fields and strokes", 1.0);
  progress.report("render", 0.0);
  HeadlessGlContext gl(image.cols, image.rows);
  gl.bind();
  BrushRenderer renderer(bristle_brushes(c.globals.brushes, seed));
  const Rect view{0, 0, image.cols, image.rows};
  const cv::Scalar canvas(c.globals.canvas_b, c.globals.canvas_g, c.globals.canvas_r);
  if (measure_coverage) {
    renderer.draw(out.strokes, view, canvas, cv::Mat(), true);
    cv::Mat cov;
    cv::cvtColor(gl.read_pixels(), cov, cv::COLOR_BGR2GRAY);
    out.coverage = cv::countNonZero(cov >= 128) / static_cast<double>(cov.total());
  }
  renderer.draw(out.strokes, view, canvas, c.globals.source_behind ? image : cv::Mat());
  out.painting = gl.read_pixels();
  progress.report("render", 1.0);
  return out;
}

FlowGrid combined_field(const PaintResult& r, cv::Size size, double cell) {
  const int nx = std::max(2, static_cast<int>(std::lround(size.width / cell)));
  const int ny = std::max(2, static_cast<int>(std::lround(size.height / cell)));
  FlowGrid g(nx, ny, {0, 0, size.width, size.height});
  const cv::Mat& l = r.regions.labels.labels;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = g.cell_centre(i, j);
      const int k = l.at<int>(std::min(static_cast<int>(c.y), size.height - 1),
                              std::min(static_cast<int>(c.x), size.width - 1));
      if (k >= 0 && k < static_cast<int>(r.fields.size()) && r.fields[k].size() > 0) {
        Vec2 u = r.fields[k].sample(c);
        if (norm(u) > 1e-9) u = normalized(u);
        g.set(i, j, u);
      }
    }
  return g;
}

StarterConfig starter_paint_config(const cv::Mat& image) {
  PaintConfig c;
  StarterConfig out;
  out.labels = mean_shift_regions(image, c.globals.segmentation);
  nlohmann::json j = c.to_json();
  j["regions"] = nlohmann::json::array();
  for (int k = 0; k < out.labels.count; ++k) {
    nlohmann::json r = {{"id", k}, {"field", c.defaults.field}};
    j["regions"].push_back(r);
  }
  out.config = j;
  return out;
}

}  // namespace inkflow::pipeline
