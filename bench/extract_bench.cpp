// Speed of stroke extraction (issue #2: a 1600 x 1000 region in <= 1 s on one core).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"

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

}  // namespace

BENCHMARK_MAIN();
