// Speed of one animation step + render (issue 4): 300 strokes on a 1600 x 1000
// painting, timeline evaluation, flesh deformation, GL rendering (Mesa
// llvmpipe, headless) and read-back. Needs EGL; skipped with a message when no
// context can be made.
#include <benchmark/benchmark.h>

#include <future>
#include <opencv2/core.hpp>

#include "core/animation/background.h"
#include "core/animation/boat_wake.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_renderer.h"
#include "walkthrough/stroke_renderer.h"

namespace {

/// The 300-stroke scene of the speed target, built once.
struct BenchScene {
  inkflow::SynthPainting p;
  inkflow::StrokeSet set;
  inkflow::FieldResult field;
  inkflow::PatternGroups groups;
  std::unique_ptr<inkflow::StrokeTimeline> timeline;
  cv::Mat background, obstacles;
  std::vector<inkflow::StrokeFlesh> ribbons;
  BenchScene() {
    using namespace inkflow;
    cv::setNumThreads(1);
    SynthOptions o = SynthOptions::dense_aged(7);
    o.width = 1600, o.height = 1000, o.strokes = 300;
    p = generate_synthetic_painting(o);
    set = extract_strokes(p.image, {}, {});
    FieldOptions fo;
    fo.direction = p.truth.flow.direction;
    NullProgress np;
    field = build_field(set, p.truth.flow_region, obstacle_mask_from_strokes(set), {}, fo, np);
    groups = group_strokes(set.strokes, field.field, field.regions);
    timeline = std::make_unique<StrokeTimeline>(set.strokes, groups, field.field, field.solid,
                                                field.regions);
    background = inpaint_strokes(p.image, set.strokes);
    obstacles = obstacle_mask_from_strokes(set);
    for (const auto& s : set.strokes) ribbons.push_back(ribbon_flesh(s, 1600, 1000));
  }
  std::vector<inkflow::StrokeMesh> meshes(double frame) const {
    std::vector<inkflow::StrokeMesh> out;
    for (std::size_t k = 0; k < set.strokes.size(); ++k)
      if (!timeline->animated(static_cast<int>(k))) out.push_back(painted_mesh(ribbons[k]));
    for (const auto& in : timeline->at(frame))
      out.push_back(instance_mesh(set.strokes[in.stroke], ribbons[in.stroke], in));
    return out;
  }
};

/// A headless GL context (1600 x 1000 unless told), bound; none (and the benchmark skipped
/// with the reason) where EGL cannot make one.
std::unique_ptr<inkflow::HeadlessGlContext> make_context(benchmark::State& state, int width = 1600,
                                                         int height = 1000) {
  try {
    auto gl = std::make_unique<inkflow::HeadlessGlContext>(width, height);
    gl->bind();
    return gl;
  } catch (const inkflow::ProcessingError& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

const BenchScene& scene() {
  static const BenchScene s;
  return s;
}

/// The whole step: timeline, flesh deformation, GL draw, read-back.
void BM_AnimateFrame(benchmark::State& state) {
  using namespace inkflow;
  const BenchScene& sc = scene();
  const auto gl = make_context(state);
  if (!gl) return;
  const StrokeRenderer renderer(sc.p.image, sc.background, sc.obstacles);
  double frame = 100;
  std::size_t drawn = 0;
  for (auto _ : state) {
    const auto meshes = sc.meshes(frame);
    drawn = meshes.size();
    renderer.draw(meshes, {0, 0, 1600, 1000});
    const cv::Mat img = gl->read_pixels();
    benchmark::DoNotOptimize(img.data);
    frame += 1;
  }
  state.counters["strokes"] = static_cast<double>(sc.set.strokes.size());
  state.counters["meshes_drawn"] = static_cast<double>(drawn);
}
BENCHMARK(BM_AnimateFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Its parts: the timeline and the deformed meshes (CPU only) ...
void BM_AnimateTimeline(benchmark::State& state) {
  const BenchScene& sc = scene();
  double frame = 100;
  for (auto _ : state) {
    const auto meshes = sc.meshes(frame);
    benchmark::DoNotOptimize(meshes.data());
    frame += 1;
  }
}
BENCHMARK(BM_AnimateTimeline)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... the GL draw of one frame's meshes (finished) ...
void BM_AnimateDraw(benchmark::State& state) {
  using namespace inkflow;
  const BenchScene& sc = scene();
  const auto gl = make_context(state);
  if (!gl) return;
  const StrokeRenderer renderer(sc.p.image, sc.background, sc.obstacles);
  const auto meshes = sc.meshes(100);
  double triangles = 0, area = 0;
  for (const auto& m : meshes)
    for (const auto& t : m.triangles) {
      ++triangles;
      area += 0.5 * std::abs(cross(m.vertices[t[1]] - m.vertices[t[0]],
                                   m.vertices[t[2]] - m.vertices[t[0]]));
    }
  for (auto _ : state) {
    renderer.draw(meshes, {0, 0, 1600, 1000});
    gl->finish();
  }
  state.counters["triangles"] = triangles;
  state.counters["ink_pixels"] = area;
}
BENCHMARK(BM_AnimateDraw)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... of which the background pass (with no strokes the keep-out overdraw is skipped) ...
void BM_AnimateDrawBackground(benchmark::State& state) {
  using namespace inkflow;
  const BenchScene& sc = scene();
  const auto gl = make_context(state);
  if (!gl) return;
  const StrokeRenderer renderer(sc.p.image, sc.background, sc.obstacles);
  for (auto _ : state) {
    renderer.draw({}, {0, 0, 1600, 1000});
    gl->finish();
  }
}
BENCHMARK(BM_AnimateDrawBackground)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... and the read-back of a finished frame.
void BM_AnimateReadBack(benchmark::State& state) {
  using namespace inkflow;
  const auto gl = make_context(state);
  if (!gl) return;
  for (auto _ : state) {
    const cv::Mat img = gl->read_pixels();
    benchmark::DoNotOptimize(img.data);
  }
}
BENCHMARK(BM_AnimateReadBack)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A boat crossing the bench scene's stream (its outline a 60 x 24 px ellipse).
inkflow::Boat bench_boat() {
  inkflow::Boat b;
  b.path = {{300, 700}, {800, 560}, {1300, 700}};
  b.speed = 1.5;
  b.radius = 30;
  b.painted_centre = {300, 700};
  for (int k = 0; k < 20; ++k) {
    const double a = 2 * M_PI * k / 20;
    b.outline.push_back({300 + 30 * std::cos(a), 700 + 12 * std::sin(a)});
  }
  return b;
}

/// One frame of a boat's wake (issue 5, Sec. 5.1): both solvers' steps and
/// the displacement field, on the bench scene's field.
void BM_BoatWakeStep(benchmark::State& state) {
  using namespace inkflow;
  const BenchScene& sc = scene();
  BoatWake wake(sc.field.field, sc.field.solid, {bench_boat()}, 1800);
  double frame = 0;
  for (auto _ : state) wake.advance_to(frame += 1);
}
BENCHMARK(BM_BoatWakeStep)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One viewer frame (issue 5): the 300-stroke water, moved by a boat's wake,
/// drawn into the flow plane's texture, then the whole scene (background,
/// flow plane, two lifted rocks, the boat) at 1280x720 from an oblique
/// camera, finished (what the viewer's loop does per frame, without the
/// window's buffer swap).
void BM_ViewerFrame(benchmark::State& state) {
  using namespace inkflow;
  const BenchScene& sc = scene();
  const auto gl = make_context(state, 1280, 720);
  if (!gl) return;
  std::vector<SceneObjectSpec> objects(3);
  const Boat boat = bench_boat();
  objects[2].name = "boat";
  objects[2].polygon = boat.outline;
  objects[2].depth = 2;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    objects[0].polygon.push_back({500 + 120 * std::cos(a), 400 + 90 * std::sin(a)});
    objects[1].polygon.push_back({1150 + 90 * std::cos(a), 650 + 70 * std::sin(a)});
  }
  objects[0].heights = {{{{480, 400}, {520, 400}}, 40.0}};
  cv::Mat water = cv::Mat::zeros(sc.p.image.size(), CV_8U);
  water(cv::Rect(sc.p.truth.flow_region.x, sc.p.truth.flow_region.y, sc.p.truth.flow_region.width,
                 sc.p.truth.flow_region.height))
      .setTo(255);
  const SceneOptions so;
  Scene scene3d = build_scene(sc.p.image, objects, water, 0, so, "bench");
  scene3d.objects[2].moving = true;
  BoatWake wake(sc.field.field, sc.field.solid, {boat}, 1800);
  const SceneRenderer renderer(scene3d, so);
  const cv::Size ws = water_texture_size(scene3d, 1280, 720);  // 1097 x 686
  WaterTexture tex(ws.width, ws.height);
  StrokeRenderer strokes(sc.p.image, sc.background, sc.obstacles);
  strokes.set_copy_size(ws.width, ws.height);
  SceneCamera cam = camera_from(default_camera(scene3d, so));
  cam.position[0] += 3, cam.position[1] += 2, cam.position[2] -= 4;
  double frame = 100;
  wake.advance_to(frame);
  auto build = [&](double f) {
    std::vector<StrokeMesh> meshes;
    for (std::size_t k = 0; k < sc.set.strokes.size(); ++k)
      if (!sc.timeline->animated(static_cast<int>(k)))
        meshes.push_back(painted_mesh(sc.ribbons[k]));
    std::vector<StrokeInstance> instances = sc.timeline->at(f);
    wake.advance_to(f);
    wake.displace(instances);
    for (const auto& in : instances)
      meshes.push_back(instance_mesh(sc.set.strokes[in.stroke], sc.ribbons[in.stroke], in));
    return meshes;
  };
  // As the viewer does: the next frame's meshes are built while GL draws this one.
  std::future<std::vector<StrokeMesh>> next = std::async(std::launch::async, build, frame);
  for (auto _ : state) {
    std::vector<StrokeMesh> meshes = next.get();
    next = std::async(std::launch::async, build, frame + 1);
    tex.bind();
    strokes.draw(meshes, {0, 0, 1600, 1000});
    gl->bind();
    const BoatPose pose = wake.pose(0, frame);
    renderer.draw(cam, 1280, 720, tex.texture(), {{pose.offset, pose.opacity}});
    gl->finish();
    frame += 1;
  }
  next.wait();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ViewerFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
