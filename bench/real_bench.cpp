// The labelled real set (tests/data/real) as users run it: preparing the
// animation (extraction, water identification, field, timeline, texture-true
// background) and one frame of the moving painting, per painting.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/output_size.h"
#include "core/image_io.h"
#include "core/project.h"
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

}  // namespace
}  // namespace inkflow
BENCHMARK_MAIN();
