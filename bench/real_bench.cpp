// The labelled real set (tests/data/real) as users run it: preparing the
// animation (extraction, water identification, field, timeline, texture-true
// background) and one frame of the moving painting, per painting.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/output_size.h"
#include "core/image_io.h"
#include "core/project.h"
#include "stroke_extraction/extract_strokes.h"
#include "tests/real/real_set.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

Project real_project(const test::RealPainting& r, std::string& file) {
  file = test::write_real_project(r, "real_bench");
  return pipeline::read_project_file(file);
}

void BM_RealPrepare(benchmark::State& state, const std::string& name) {
  const test::RealPainting r = test::load_real_painting(name);
  std::string file;
  const Project p = real_project(r, file);
  NullProgress np;
  for (auto _ : state)
    benchmark::DoNotOptimize(pipeline::prepare_animation(p, file, std::nullopt, 1u, np));
}

void BM_RealFrame(benchmark::State& state, const std::string& name) {
  const test::RealPainting r = test::load_real_painting(name);
  std::string file;
  const Project p = real_project(r, file);
  NullProgress np;
  const auto scene = pipeline::prepare_animation(p, file, std::nullopt, 1u, np);
  pipeline::FrameRenderer renderer(*scene, r.painting.cols, r.painting.rows);
  double frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(frame += 1));
}

BENCHMARK_CAPTURE(BM_RealPrepare, lanying_lake, std::string("lanying_lake"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RealPrepare, wangximeng_lake, std::string("wangximeng_lake"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RealFrame, lanying_lake, std::string("lanying_lake"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RealFrame, wangximeng_lake, std::string("wangximeng_lake"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// One frame of the bundled sample (samples/lanying_lake: the 2400 x 1516
/// scan, a 920 x 340 region) at 1920 wide, the size `animate` writes by
/// default: the regions' box is a tenth of the frame.
void BM_SampleFrame(benchmark::State& state) {
  const std::string file = std::string(INKFLOW_SOURCE_DIR) + "/samples/lanying_lake/project.json";
  const Project p = pipeline::read_project_file(file);
  NullProgress np;
  const auto scene = pipeline::prepare_animation(p, file, std::nullopt, 1u, np);
  const cv::Size size =
      pipeline::output_frame(scene->painting.size(), std::nullopt, pipeline::FitMode::kFit, true)
          .frame;
  pipeline::FrameRenderer renderer(*scene, size.width, size.height);
  double frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(frame += 1));
}
BENCHMARK(BM_SampleFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Extraction of a fine scan: the sample's whole scan at twice its size
/// (4800 x 3032), the rectangle round its lake and river (3740 x 2000 px),
/// at scale 1 and 2 (what init looks at). Hundreds of ink masses and
/// thousands of blobs, which swept the whole image each until 2026-12-18
/// (`inkflow extract` of it at scale 1: 24.8 s, then 12.9 s; here 8.1 s
/// and 5.2 s at scale 1 and 2 after).
void BM_ExtractFineScan(benchmark::State& state) {
  const cv::Mat scan =
      read_image_bgr(std::string(INKFLOW_SOURCE_DIR) + "/samples/lanying_lake/lanying_lake_01.jpg");
  cv::Mat fine;
  cv::resize(scan, fine, {}, 2, 2, cv::INTER_CUBIC);
  const FlowRegions regions{{Rect{1040, 1000, 3740, 2000}}, {}};
  ExtractOptions o;
  o.scale = static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(extract_strokes(fine, regions, o));
}
BENCHMARK(BM_ExtractFineScan)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace inkflow
BENCHMARK_MAIN();
