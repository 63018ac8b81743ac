// Speed of one animation step + render (issue 4): 300 strokes on a 1600 x 1000
// painting, timeline evaluation, flesh deformation, GL rendering (Mesa
// llvmpipe, headless) and read-back. Needs EGL; skipped with a message when no
// context can be made.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "core/animation/background.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace {

void BM_AnimateFrame(benchmark::State& state) {
  using namespace inkflow;
  cv::setNumThreads(1);
  SynthOptions o = SynthOptions::dense_aged(7);
  o.width = 1600, o.height = 1000, o.strokes = 300;
  const SynthPainting p = generate_synthetic_painting(o);
  const StrokeSet set = extract_strokes(p.image, {}, {});
  FieldOptions fo;
  fo.direction = p.truth.flow.direction;
  NullProgress np;
  const FieldResult field =
      build_field(set, p.truth.flow_region, obstacle_mask_from_strokes(set), {}, fo, np);
  const PatternGroups groups = group_strokes(set.strokes, field.field, field.regions);
  const StrokeTimeline timeline(set.strokes, groups, field.field, field.solid, field.regions);
  const cv::Mat background = inpaint_strokes(p.image, set.strokes);
  std::unique_ptr<HeadlessGlContext> gl;
  try {
    gl = std::make_unique<HeadlessGlContext>(1600, 1000);
  } catch (const ProcessingError& e) {
    state.SkipWithError(e.what());
    return;
  }
  gl->bind();
  const StrokeRenderer renderer(p.image, background);
  double frame = 100;
  std::size_t drawn = 0;
  for (auto _ : state) {
    std::vector<StrokeMesh> meshes;
    for (const auto& in : timeline.at(frame))
      meshes.push_back(instance_mesh(set.strokes[in.stroke], in));
    drawn = meshes.size();
    renderer.draw(meshes, {0, 0, 1600, 1000});
    const cv::Mat img = gl->read_pixels();
    benchmark::DoNotOptimize(img.data);
    frame += 1;
  }
  state.counters["strokes"] = static_cast<double>(set.strokes.size());
  state.counters["instances_drawn"] = static_cast<double>(drawn);
}
BENCHMARK(BM_AnimateFrame)->Unit(benchmark::kMillisecond);

}  // namespace
