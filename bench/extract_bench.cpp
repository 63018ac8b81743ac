// Speed of stroke extraction (issue #2: a 1600 x 1000 region in <= 1 s on one core)
// and of the whole field builder (issue #3).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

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
