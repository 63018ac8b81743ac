// Painterly rendering (issue 15): 6,000 textured curved strokes drawn at
// 640 x 480 by the GL brush renderer (headless EGL; llvmpipe here), and the
// whole paint of the bundled Starry Night (regions, fields, strokes, render).
#include <benchmark/benchmark.h>

#include <cmath>

#include "app/pipeline/paint_animation.h"
#include "app/pipeline/paint_pipeline.h"
#include "core/image_io.h"
#include "core/painterly/bristle_brush.h"
#include "core/painterly/density_control.h"
#include "core/random_stream.h"
#include "walkthrough/brush_renderer.h"
#include "walkthrough/headless_gl.h"

namespace {

using namespace inkflow;

/// 6,000 curved strokes over 640 x 480: arcs 20-40 px long, 4-7 px wide.
std::vector<BrushStroke> curved_strokes() {
  std::vector<BrushStroke> out;
  RandomStream rng(3);
  for (int k = 0; k < 6000; ++k) {
    BrushStroke s;
    s.width = rng.uniform(4, 7);
    s.colour = cv::Vec3f(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()),
                         static_cast<float>(rng.uniform()));
    s.brush = k % 6;
    const Vec2 c{rng.uniform(0, 640), rng.uniform(0, 480)};
    const double a0 = rng.uniform(0, 2 * M_PI), len = rng.uniform(20, 40), r = 30;
    for (int i = 0; i <= 16; ++i) {
      const double a = a0 + (i - 8) * len / 16 / r;
      s.spine.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)} * 0.3 +
                        Vec2{(i - 8) * len / 16, 0});
    }
    out.push_back(std::move(s));
  }
  return out;
}

void BM_BrushRender6000(benchmark::State& state) {
  HeadlessGlContext gl(640, 480);
  gl.bind();
  BrushRenderer r(bristle_brushes(6, 1));
  const auto strokes = curved_strokes();
  for (auto _ : state) {
    r.draw(strokes, {0, 0, 640, 480}, cv::Scalar(230, 230, 230));
    gl.finish();
  }
  state.counters["vertices"] = static_cast<double>(r.last_vertices());
}
BENCHMARK(BM_BrushRender6000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PaintStarryNight(benchmark::State& state) {
  const std::string dir = std::string(INKFLOW_SOURCE_DIR) + "/samples/starry_night";
  const cv::Mat img = read_image_bgr(dir + "/starry_night.jpg");
  const PaintConfig c = read_paint_config(dir + "/paint.json");
  NullProgress np;
  std::size_t strokes = 0;
  for (auto _ : state) strokes = pipeline::paint_image(img, c, std::nullopt, np).strokes.size();
  state.counters["strokes"] = static_cast<double>(strokes);
}
BENCHMARK(BM_PaintStarryNight)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

/// One frame's density control over 10,000 strokes at 640 x 360: Halton
/// centres jittered, so some pairs are close and some triangles large.
void BM_DensityControl10000(benchmark::State& state) {
  std::vector<Vec2> pts;
  std::vector<double> ages;
  RandomStream rng(9);
  for (const Vec2& h : halton_points(10000))
    pts.push_back({h.x * 640 + rng.uniform(-2, 2), h.y * 360 + rng.uniform(-2, 2)}),
        ages.push_back(rng.uniform(0, 100));
  for (auto& p : pts) p.x = std::clamp(p.x, 0.0, 639.9), p.y = std::clamp(p.y, 0.0, 359.9);
  DensityOptions o;
  o.max_area = 40;
  std::size_t edits = 0;
  for (auto _ : state) {
    const DensityEdit e = density_control(pts, ages, {640, 360}, o);
    edits = e.inserted.size() + e.removed.size();
  }
  state.counters["edits"] = static_cast<double>(edits);
}
BENCHMARK(BM_DensityControl10000)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One whole frame of the bundled clip's painterly animation at 640 x 360
/// (issue 16): the sky re-grown and its fluid stepped, Horn-Schunck flow for
/// the rest, advection, density control, fades, recolouring, re-tracing and
/// the GL render with read-back, at about 6,000 strokes (the sample's
/// spacings widened from 4 and 5 to 5 and 6 px). Frames 1..47 of the clip
/// are decoded once.
void BM_PaintAnimationFrame(benchmark::State& state) {
  const std::string dir = std::string(INKFLOW_SOURCE_DIR) + "/samples/bunny_clip";
  PaintConfig config = read_paint_config(dir + "/paint.json");
  // The frame: about 6,000 strokes (the sample draws about 9,000).
  config.defaults.strokes.spacing = 5;
  config.settings[0].strokes.spacing = 6;
  pipeline::PaintFrames frames(dir + "/big_buck_bunny_clip_640x360.mp4", std::nullopt, 48);
  std::vector<cv::Mat> clip;
  for (int f = 0; f < 48; ++f) clip.push_back(frames.frame(f).clone());
  const std::vector<cv::Mat> none(config.selectors.size());
  pipeline::PaintAnimator a(config, 3, false, frames.size(), frames.identity());
  a.paint(clip[0], none);
  int f = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.paint(clip[f], none));
    f = f % 47 + 1;  // 40 iterations: frames 1..40 in order
  }
  state.counters["strokes"] = static_cast<double>(a.stroke_count());
}
BENCHMARK(BM_PaintAnimationFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(40);

}  // namespace
