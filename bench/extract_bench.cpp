// Speed of stroke extraction (issue #2: a 1600 x 1000 region in <= 1 s on one core)
// and of the whole field builder (issue #3).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/field/build_field.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/ink_density.h"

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

/// Extraction of a crisp fish-scale net (staggered rows of dark arcs 18 px
/// wide, rows 8 px apart, over 860 x 400 px): its touching arcs trace as long
/// zigzags, each fitted with hundreds of B-spline controls (a dense QR took
/// 36 s for the whole set, the banded sparse solve about 2 s).
void BM_ExtractCrispNet(benchmark::State& state) {
  cv::setNumThreads(1);
  cv::Mat img(560, 900, CV_8UC3, cv::Scalar(170, 200, 215));
  for (int row = 0, y = 90; y < 480; ++row, y += 8)
    for (int x = 20 - (row % 2 ? 9 : 0); x < 880; x += 18)
      cv::ellipse(img, {x, y}, {9, 6}, 0, 200, 340, cv::Scalar(70, 80, 90), 2, cv::LINE_AA);
  inkflow::FlowRegions regions;
  regions.rects.push_back({20, 80, 860, 400});
  std::size_t strokes = 0;
  for (auto _ : state) {
    const auto set = inkflow::extract_strokes(img, regions, {});
    strokes = set.strokes.size();
    benchmark::DoNotOptimize(strokes);
  }
  state.counters["strokes"] = static_cast<double>(strokes);
}
BENCHMARK(BM_ExtractCrispNet)->Unit(benchmark::kMillisecond)->Iterations(1);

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
