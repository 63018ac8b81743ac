// Poisson blending of a stroke group (issue 14): inkflow's solver against
// OpenCV's seamlessClone on the same source, target and a 600 x 400 mask of
// wavy strokes, in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <filesystem>

#include "app/pipeline/transfer_pipeline.h"
#include "core/transfer/poisson_blend.h"

namespace {

struct Blend {
  cv::Mat source, target, omega;
};

/// 800 x 600 paintings; Ω: 12 wavy strokes closed and grown, spanning 600 x 400.
const Blend& blend_case() {
  static const Blend b = [] {
    Blend c;
    c.source = cv::Mat(600, 800, CV_8UC3, cv::Scalar(246, 246, 246));
    c.target = cv::Mat(600, 800, CV_8UC3, cv::Scalar(150, 182, 206));
    cv::Mat strokes = cv::Mat::zeros(600, 800, CV_8U);
    for (int k = 0; k < 12; ++k) {
      std::vector<cv::Point> pts;
      for (int x = 100; x <= 700; x += 4)
        pts.emplace_back(x, static_cast<int>(110 + 34 * k + 8 * std::sin(x / 19.0 + k)));
      cv::polylines(c.source, pts, false, cv::Scalar(70, 75, 80), 3, cv::LINE_AA);
      cv::polylines(strokes, pts, false, cv::Scalar(255), 5);
    }
    c.omega = inkflow::group_mask(strokes, 6);
    cv::dilate(c.omega, c.omega, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
    return c;
  }();
  return b;
}

void BM_PoissonBlend(benchmark::State& state) {
  const Blend& c = blend_case();
  for (auto _ : state)
    benchmark::DoNotOptimize(inkflow::poisson_blend(c.source, c.target, c.omega));
}
BENCHMARK(BM_PoissonBlend)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The same equation as seamlessClone's: each channel guided by its own gradient.
void BM_PoissonBlendChannels(benchmark::State& state) {
  const Blend& c = blend_case();
  inkflow::PoissonBlendOptions o;
  o.guide = "channels";
  o.darken_only = false;
  for (auto _ : state)
    benchmark::DoNotOptimize(inkflow::poisson_blend(c.source, c.target, c.omega, o));
}
BENCHMARK(BM_PoissonBlendChannels)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SeamlessClone(benchmark::State& state) {
  const Blend& c = blend_case();
  const cv::Rect box = cv::boundingRect(c.omega);
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  cv::Mat out;
  for (auto _ : state)
    cv::seamlessClone(c.source, c.target, c.omega, centre, out, cv::NORMAL_CLONE);
}
BENCHMARK(BM_SeamlessClone)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The README's sample as a user runs it: Lan Ying's four ripple groups
/// tiled over Xie Shichen's bare lake (source prepared, fill, blends,
/// outputs written).
void BM_TransferFillSample(benchmark::State& state) {
  namespace fs = std::filesystem;
  const std::string root = INKFLOW_SOURCE_DIR;
  const fs::path out = fs::temp_directory_path() / "inkflow_bench_transfer";
  fs::create_directories(out);
  inkflow::pipeline::TransferRequest rq;
  rq.from = root + "/samples/lanying_lake/project.json";
  rq.to = root + "/samples/xieshichen_lake/xieshichen_lake_01.jpg";
  rq.fill = root + "/samples/xieshichen_lake/water.json";
  rq.groups = {0, 1, 2, 3};
  rq.out = (out / "project.json").string();
  inkflow::NullProgress np;
  int placements = 0;
  for (auto _ : state) placements = inkflow::pipeline::run_transfer(rq, np).placements;
  state.counters["placements"] = placements;
}
BENCHMARK(BM_TransferFillSample)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
