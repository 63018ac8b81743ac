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

PaintRegions paint_regions(const cv::Mat& image, const PaintConfig& c) {
  PaintRegions out;
  const std::string where = c.file.empty() ? std::string("paint config") : c.file;
  out.labels = mean_shift_regions(image, c.globals.segmentation);
  // Ids in the config are the mean-shift ids (as --init draws them); after
  // the merges each maps to the id of the region it joined.
  const int segments = out.labels.count;
  std::vector<cv::Point> first(segments, cv::Point(-1, -1));
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      cv::Point& f = first[out.labels.labels.at<int>(y, x)];
      if (f.x < 0) f = {x, y};
    }
  if (!c.merge.empty()) out.labels = merge_regions(out.labels, c.merge, where + ": merge");
  std::vector<int> now(segments);
  for (int k = 0; k < segments; ++k) now[k] = out.labels.labels.at<int>(first[k]);
  out.settings.assign(out.labels.count, c.defaults);
  out.cleaned = cleaned_sobel(image, c.globals.edges);
  const cv::Mat& cleaned = out.cleaned;
  for (std::size_t k = 0; k < c.selectors.size(); ++k) {
    const RegionSelector& s = c.selectors[k];
    if (!s.ids.empty()) {
      for (int id : s.ids) {
        if (id >= segments)
          throw InputError(s.where, "no region " + std::to_string(id) + ": the regions are 0.." +
                                        std::to_string(segments - 1) +
                                        " (inkflow paint --init draws them)");
        out.settings[now[id]] = c.settings[k];
      }
      continue;
    }
    cv::Mat mask;
    if (!s.seeds.empty()) {
      mask = grow_region(cleaned, s.seeds, s.g, s.where);
    } else {
      mask = read_image_gray(s.mask);
      if (mask.size() != image.size())
        throw InputError(s.mask, "is " + std::to_string(mask.cols) + "x" +
                                     std::to_string(mask.rows) + ", the image is " +
                                     std::to_string(image.cols) + "x" + std::to_string(image.rows));
      mask = mask != 0;
    }
    if (cv::countNonZero(mask) == 0) throw InputError(s.where, "the region is empty");
    out.labels.labels.setTo(out.labels.count, mask);
    ++out.labels.count;
    out.settings.push_back(c.settings[k]);
  }
  return out;
}

FlowGrid region_field(const cv::Mat& image, const cv::Mat& mask, const RegionPaint& s, double cell,
                      std::uint64_t seed) {
  const cv::Rect inner = cv::boundingRect(mask);
  INKFLOW_CHECK(inner.area() > 0);
  const int pad = static_cast<int>(2 * cell);
  const cv::Rect box =
      cv::Rect(inner.x - pad, inner.y - pad, inner.width + 2 * pad, inner.height + 2 * pad) &
      cv::Rect(0, 0, image.cols, image.rows);
  const int nx = std::max(2, static_cast<int>(std::lround(box.width / cell)));
  const int ny = std::max(2, static_cast<int>(std::lround(box.height / cell)));
  const Rect r{box.x, box.y, box.width, box.height};
  auto rbf = [&] {
    try {
      return region_rbf_field(mask, nx, ny, r, s.rbf);
    } catch (const ProcessingError&) {
      return gradient_normal_field(image, nx, ny, r);  // a sliver: no border to follow
    }
  };
  PainterlyFluidOptions fo = s.fluid;
  fo.seed = stream_key(seed, fo.seed);
  if (s.field == "constant") return constant_field(nx, ny, r, s.angle_deg);
  if (s.field == "gradient") return gradient_normal_field(image, nx, ny, r);
  if (s.field == "rbf") return rbf();
  if (s.field == "fluid") return painterly_fluid_field(mask, nx, ny, r, fo);
  if (s.field == "vortex") {
    VortexOptions vo = s.vortex;
    vo.seed = stream_key(seed, vo.seed);
    return painterly_fluid_field(mask, nx, ny, r, fo, nullptr, &vo);
  }
  INKFLOW_CHECK(s.field == "hybrid");
  const FlowGrid t = rbf();
  const FlowGrid v = painterly_fluid_field(mask, nx, ny, r, fo, &t);
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
  return hybrid_field(t, v, dist, s.hybrid);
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
  // Regions are independent: their fields and strokes in parallel (each
  // region's random choices come from its own stream, so the result does
  // not depend on the threads), gathered in region order.
  out.fields.assign(n, FlowGrid());
  std::vector<std::vector<BrushStroke>> per(n);
  progress.report("fields and strokes", 0.0);
  cv::parallel_for_(
      cv::Range(0, n),
      [&](const cv::Range& range) {
        for (int k = range.start; k < range.end; ++k) {
          const cv::Mat mask = out.regions.labels.labels == k;
          if (cv::countNonZero(mask) == 0) continue;
          const RegionPaint& s = out.regions.settings[k];
          out.fields[k] = region_field(image, mask, s, c.globals.cell, stream_key(seed, k));
          per[k] = place_strokes(image, out.regions.labels.labels, k, out.fields[k], cleaned,
                                 s.strokes, stream_key(seed, 0x7061696eULL /* "pain" */));
        }
      },
      n);
  for (auto& st : per) out.strokes.insert(out.strokes.end(), st.begin(), st.end());
  progress.report("fields and strokes", 1.0);
  // A seeded drawing order (no region painted wholly over another).
  RandomStream rng(stream_key(seed, 0x6f726472ULL /* "ordr" */));
  for (std::size_t k = out.strokes.size(); k > 1; --k)
    std::swap(out.strokes[k - 1],
              out.strokes[static_cast<std::size_t>(rng.integer(0, static_cast<int>(k) - 1))]);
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
