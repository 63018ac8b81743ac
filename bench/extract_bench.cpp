// Speed of stroke extraction (issue #2: a 1600 x 1000 region in <= 1 s on one core)
// and of the whole field builder (issue #3).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/field/build_field.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/ink_density.h"
#include "stroke_extraction/water_strokes.h"

namespace {

void BM_ExtractStrokes(benchmark::State& state) {
  cv::setNumThreads(1);  // one core, as the issue measures
  inkflow::SynthOptions o = inkflow::SynthOptions::dense_aged(7);
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  o.strokes = o.width * o.height / 4800;  // the dense preset's density
  const auto painting = inkflow::generate_synthetic_painting(o);
  std::size_t strokes = 0;
  for (auto _ : state) {
    const auto set = inkflow::extract_strokes(painting.image, {}, {});
    strokes = set.strokes.size();
    benchmark::DoNotOptimize(strokes);
  }
  state.counters["strokes"] = static_cast<double>(strokes);
}
BENCHMARK(BM_ExtractStrokes)->Args({640, 480})->Args({1600, 1000})->Unit(benchmark::kMillisecond);

/// The scan's darkest ink (extraction reads it on the whole painting, reduced
/// to at most 1.5 Mpx) on a synthetic painting of the given size.
void BM_ScanDarkestInk(benchmark::State& state) {
  cv::setNumThreads(1);
  inkflow::SynthOptions o = inkflow::SynthOptions::dense_aged(7);
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  o.strokes = o.width * o.height / 4800;
  const auto painting = inkflow::generate_synthetic_painting(o);
  double d = 0;
  for (auto _ : state) {
    d = inkflow::scan_darkest_ink(painting.image);
    benchmark::DoNotOptimize(d);
  }
  state.counters["darkest"] = d;
}
BENCHMARK(BM_ScanDarkestInk)->Args({1600, 1000})->Args({2400, 1500})->Unit(benchmark::kMillisecond);

/// Extraction and water identification of a crisp fish-scale net (staggered
/// rows of dark arcs 18 px wide, rows 8 px apart) on a painting of
/// range(0) x range(1) px, its rectangle 20 px in from the sides and 80 px
/// from the top and bottom. Its arcs touch and trace arc by arc (a mesh):
/// 2528 strokes at 900 x 560, about 12800 at 1920 x 1200. When its arcs
/// still traced as zigzags of hundreds of B-spline controls a dense QR took
/// 36 s at 900 x 560; the whirl test's arc clustering, cubic in the arcs,
/// took 70 s at 1920 x 1200 until it stopped at the first vote too small.
void BM_ExtractCrispNet(benchmark::State& state) {
  cv::setNumThreads(1);
  const int W = static_cast<int>(state.range(0)), H = static_cast<int>(state.range(1));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(170, 200, 215));
  for (int row = 0, y = 90; y < H - 80; ++row, y += 8)
    for (int x = 20 - (row % 2 ? 9 : 0); x < W - 20; x += 18)
      cv::ellipse(img, {x, y}, {9, 6}, 0, 200, 340, cv::Scalar(70, 80, 90), 2, cv::LINE_AA);
  inkflow::FlowRegions regions;
  const inkflow::Rect rect{20, 80, W - 40, H - 160};
  regions.rects.push_back(rect);
  cv::Mat region = cv::Mat::zeros(H, W, CV_8U);
  region(cv::Rect(rect.x, rect.y, rect.width, rect.height)).setTo(255);
  std::size_t strokes = 0;
  for (auto _ : state) {
    auto set = inkflow::extract_strokes(img, regions, {});
    const auto id = inkflow::identify_water_strokes(img, region, set, {1, 0}, false, {}, cv::Mat());
    strokes = set.strokes.size();
    benchmark::DoNotOptimize(id.painted);
  }
  state.counters["strokes"] = static_cast<double>(strokes);
}
BENCHMARK(BM_ExtractCrispNet)
    ->Args({900, 560})
    ->Args({1920, 1200})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

/// The whole field builder (inkflow field) on a 640x480 synthetic painting's
/// extracted strokes, 256x256 grid.
void BM_BuildField(benchmark::State& state) {
  using namespace inkflow;
  cv::setNumThreads(1);
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  const SynthPainting p = generate_synthetic_painting(o);
  const StrokeSet set = extract_strokes(p.image, {}, {});
  const cv::Mat mask = obstacle_mask_from_strokes(set);
  FieldOptions fo;
  fo.direction = p.truth.flow.direction;
  NullProgress np;
  for (auto _ : state) {
    const FieldResult r = build_field(set, p.truth.flow_region, mask, {}, fo, np);
    benchmark::DoNotOptimize(r.field.u.data());
  }
}
BENCHMARK(BM_BuildField)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
