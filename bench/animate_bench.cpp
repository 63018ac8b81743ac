// Speed of `inkflow animate` as users run it (issue 4; issue 12: the bench
// links the pipeline library the command runs): a 300-stroke dense, aged
// synthetic painting of 1600 x 1000 written as a project with a boat crossing
// its stream, prepared by pipeline::prepare_animation (extraction, water
// identification, field, groups, timeline, texture-true background, the
// boat's wake), then one frame: timeline, flesh deformation, GL rendering
// (Mesa llvmpipe, headless) and read-back. Needs EGL; the GL benchmarks are
// skipped with a message when no context can be made.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <future>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/camera_tour.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/scene_pipeline.h"
#include "core/animation/boat_wake.h"
#include "core/animation/texture_fill.h"
#include "core/animation/texture_flow.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/synth/synthetic_painting.h"
#include "core/video_writer.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_gltf.h"
#include "walkthrough/scene_renderer.h"
#include "walkthrough/stroke_renderer.h"

namespace {

constexpr int kWidth = 1600, kHeight = 1000;

/// The boat's path and outline (a 60 x 24 px ellipse) across the stream.
inkflow::Polyline boat_path() {
  return {{300, 700}, {800, 560}, {1300, 700}};
}
inkflow::Polyline boat_outline() {
  inkflow::Polyline out;
  for (int k = 0; k < 20; ++k) {
    const double a = 2 * M_PI * k / 20;
    out.push_back({300 + 30 * std::cos(a), 700 + 12 * std::sin(a)});
  }
  return out;
}

/// The speed target's project, written once.
const inkflow::test::SyntheticProject& bench_project() {
  using namespace inkflow;
  static const test::SyntheticProject p = [] {
    cv::setNumThreads(1);
    SynthOptions o = SynthOptions::dense_aged(7);
    o.width = kWidth, o.height = kHeight, o.strokes = 300;
    return test::write_synthetic_project(
        o, "inkflow_animate_bench", [](SynthPainting&, Project& pr) {
          SceneObjectSpec boat;
          boat.name = "boat";
          boat.polygon = boat_outline();
          boat.depth = 2;
          pr.scene_objects = {boat};
          ProjectObject mover;
          mover.name = "boat";
          mover.path = boat_path();
          mover.duration = 1050 / (1.5 * 30);  // 1.5 px per frame at 30 fps
          mover.radius = 30;
          pr.objects = {mover};
        });
  }();
  return p;
}

/// The project prepared as `inkflow animate` prepares it, once.
const inkflow::pipeline::AnimationScene& scene() {
  using namespace inkflow;
  static const std::unique_ptr<pipeline::AnimationScene> s = [] {
    NullProgress np;
    const auto& p = bench_project();
    return pipeline::prepare_animation(p.project, p.file, std::nullopt, 1u, np, 30);
  }();
  return *s;
}

/// Preparing the animation (GL-free): what `animate` does before its first frame.
void BM_AnimatePrepare(benchmark::State& state) {
  using namespace inkflow;
  const auto& p = bench_project();
  NullProgress np;
  std::size_t moving = 0;
  for (auto _ : state) {
    const auto s = pipeline::prepare_animation(p.project, p.file, std::nullopt, 1u, np, 30);
    moving = s->animated_count();
  }
  state.counters["strokes_moving"] = static_cast<double>(moving);
}
BENCHMARK(BM_AnimatePrepare)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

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

/// The whole step of `animate`: the water's texture, timeline and boat wake,
/// flesh deformation, GL draw, read-back, the outside copy and the boat sprite.
void BM_AnimateFrame(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  std::unique_ptr<pipeline::FrameRenderer> renderer;
  try {
    renderer = std::make_unique<pipeline::FrameRenderer>(sc, kWidth, kHeight);
  } catch (const ProcessingError& e) {
    state.SkipWithError(e.what());
    return;
  }
  double frame = 100;
  for (auto _ : state) {
    const cv::Mat img = renderer->render(frame);
    benchmark::DoNotOptimize(img.data);
    frame += 1;
  }
  state.counters["strokes"] = static_cast<double>(sc.strokes.strokes.size());
  state.counters["strokes_moving"] = static_cast<double>(sc.animated_count());
}
BENCHMARK(BM_AnimateFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Its parts: the timeline, the boat's wake and the deformed meshes (CPU only) ...
void BM_AnimateTimeline(benchmark::State& state) {
  const auto& sc = scene();
  double frame = 100;
  std::size_t drawn = 0;
  for (auto _ : state) {
    const auto meshes = sc.meshes(frame);
    drawn = meshes.size();
    benchmark::DoNotOptimize(meshes.data());
    frame += 1;
  }
  state.counters["meshes_drawn"] = static_cast<double>(drawn);
}
BENCHMARK(BM_AnimateTimeline)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... the GL draw of one frame's meshes (finished), on a renderer built as
/// FrameRenderer builds it ...
void BM_AnimateDraw(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  const auto gl = make_context(state);
  if (!gl) return;
  const StrokeRenderer renderer(sc.painting, sc.background, sc.keep_out, sc.ink_share);
  const auto meshes = sc.meshes(100);
  double triangles = 0, area = 0;
  for (const auto& m : meshes)
    for (const auto& t : m.triangles) {
      ++triangles;
      area += 0.5 * std::abs(cross(m.vertices[t[1]] - m.vertices[t[0]],
                                   m.vertices[t[2]] - m.vertices[t[0]]));
    }
  for (auto _ : state) {
    renderer.draw(meshes, {0, 0, kWidth, kHeight});
    gl->finish();
  }
  state.counters["triangles"] = triangles;
  state.counters["ink_pixels"] = area;
}
BENCHMARK(BM_AnimateDraw)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... of which the background pass (with no strokes the keep-out overdraw is skipped) ...
void BM_AnimateDrawBackground(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  const auto gl = make_context(state);
  if (!gl) return;
  const StrokeRenderer renderer(sc.painting, sc.background, sc.keep_out, sc.ink_share);
  for (auto _ : state) {
    renderer.draw({}, {0, 0, kWidth, kHeight});
    gl->finish();
  }
}
BENCHMARK(BM_AnimateDrawBackground)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... the water's moving texture at one frame (CPU) ...
void BM_AnimateTexture(benchmark::State& state) {
  const auto& sc = scene();
  if (!sc.texture) {
    state.SkipWithError("the bench painting's water has no moving texture");
    return;
  }
  cv::Mat base = sc.background.clone();
  double frame = 100;
  for (auto _ : state) {
    sc.texture->apply(frame, base);
    benchmark::DoNotOptimize(base.data);
    frame += 1;
  }
}
BENCHMARK(BM_AnimateTexture)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The texture's domain off the shore (off_the_shore) on a 1920 x 1200 lake
/// with a bank, a river and 60 boats ...
void BM_OffTheShore(benchmark::State& state) {
  cv::Mat water(1200, 1920, CV_8U, cv::Scalar(255));
  water(cv::Rect(0, 0, 1920, 200)).setTo(0);
  water(cv::Rect(0, 1000, 1920, 200)).setTo(0);
  water(cv::Rect(900, 1000, 40, 200)).setTo(255);
  for (int k = 0; k < 60; ++k) water(cv::Rect(100 + 29 * k, 300 + (k * 97) % 600, 30, 8)).setTo(0);
  const inkflow::TextureFlowOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(inkflow::off_the_shore(water, o).data);
}
BENCHMARK(BM_OffTheShore)->Unit(benchmark::kMillisecond)->UseRealTime();

/// ... the texture-true background of the bench painting's moving strokes
/// (the argument: TextureFillOptions::max_grain_gain, 1 = no grain match) ...
void BM_TextureFill(benchmark::State& state) {
  const auto& sc = scene();
  inkflow::TextureFillOptions o;
  o.max_grain_gain = static_cast<double>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(inkflow::texture_fill(sc.painting, sc.hole, sc.ink, o).data);
}
BENCHMARK(BM_TextureFill)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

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

/// One frame of a boat's wake (issue 5, Sec. 5.1): both solvers' steps and
/// the displacement field, on the prepared scene's field.
void BM_BoatWakeStep(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  Boat b;
  b.path = boat_path();
  b.speed = 1.5;
  b.radius = 30;
  b.painted_centre = b.path.front();
  b.outline = boat_outline();
  BoatWake wake(sc.field.field, sc.field.solid, {b}, 1800);
  double frame = 0;
  for (auto _ : state) wake.advance_to(frame += 1);
}
BENCHMARK(BM_BoatWakeStep)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The bench project's 2.5D scene: its boat and two lifted rocks.
const inkflow::Scene& bench_scene3d() {
  using namespace inkflow;
  static const Scene scene = [] {
    Project project = bench_project().project;
    std::vector<SceneObjectSpec> rocks(2);
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24;
      rocks[0].polygon.push_back({500 + 120 * std::cos(a), 400 + 90 * std::sin(a)});
      rocks[1].polygon.push_back({1150 + 90 * std::cos(a), 650 + 70 * std::sin(a)});
    }
    rocks[0].name = "rock 1", rocks[1].name = "rock 2";
    rocks[0].heights = {{{{480, 400}, {520, 400}}, 40.0}};
    project.scene_objects.insert(project.scene_objects.end(), rocks.begin(), rocks.end());
    return pipeline::project_scene(project, bench_project().file, SceneOptions());
  }();
  return scene;
}

/// One viewer frame (issue 5): the 300-stroke water, moved by the boat's
/// wake, drawn into the flow plane's texture, then the project's scene
/// (background, flow plane, two lifted rocks, the boat) at 1280x720 from an
/// oblique camera, finished (what the viewer's loop does per frame, without
/// the window's buffer swap).
void BM_ViewerFrame(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  const auto gl = make_context(state, 1280, 720);
  if (!gl) return;
  const SceneOptions so;
  const Scene& scene3d = bench_scene3d();
  const SceneRenderer renderer(scene3d, so);
  const cv::Size ws = water_texture_size(scene3d, 1280, 720);
  WaterTexture tex(ws.width, ws.height);
  StrokeRenderer strokes(sc.painting, sc.background, sc.keep_out, sc.ink_share);
  strokes.set_copy_size(ws.width, ws.height);
  SceneCamera cam = camera_from(default_camera(scene3d, so));
  cam.position[0] += 3, cam.position[1] += 2, cam.position[2] -= 4;
  double frame = 100;
  // As the viewer does: the next frame's meshes are built while GL draws this one.
  auto build = [&](double f) { return sc.meshes(f); };
  std::future<std::vector<StrokeMesh>> next = std::async(std::launch::async, build, frame);
  for (auto _ : state) {
    std::vector<StrokeMesh> meshes = next.get();
    const std::vector<ObjectPose> poses = pipeline::moving_poses(scene3d, &sc, frame);
    next = std::async(std::launch::async, build, frame + 1);
    tex.bind();
    strokes.draw(meshes, {0, 0, kWidth, kHeight});
    gl->bind();
    renderer.draw(cam, 1280, 720, tex.texture(), poses);
    gl->finish();
    frame += 1;
  }
  next.wait();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ViewerFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One frame of `inkflow tour --path orbit` at 1280x720 (issue 13: >= 5
/// frames/s on llvmpipe): the camera of the orbit at the frame, the water
/// drawn into the flow plane's texture, the scene (background, flow plane,
/// two lifted rocks, the boat) drawn and read back as an image, as the
/// command does before encoding.
void BM_TourFrame(benchmark::State& state) {
  using namespace inkflow;
  const auto& sc = scene();
  if (!make_context(state, 16, 16)) return;  // skips without GL
  const SceneOptions so;
  const Scene& scene3d = bench_scene3d();
  const pipeline::CameraTour tour =
      pipeline::preset_tour(pipeline::TourPath::kOrbit, camera_from(default_camera(scene3d, so)),
                            scene3d.painting.cols * so.units_per_pixel, 10.0);
  pipeline::ShotRenderer renderer(scene3d, &sc, so, 1280, 720);
  int frame = 100;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.render(tour.at(frame / 30.0), frame));
    ++frame;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TourFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Encoding one second (30 frames) of a 1920 x 1212 clip of the Lan Ying
/// sample's scan at the default CRF, by x264 preset (0 "medium", x264's own
/// default; 1 "fast", inkflow's; 2 "faster"): the frames are the scan with a
/// band of its lake sliding a pixel a frame, so the encoder meets still paper
/// and moving ink as in a clip of the animation.
void BM_EncodeH264(benchmark::State& state) {
  using namespace inkflow;
  static const char* presets[] = {"medium", "fast", "faster"};
  cv::Mat scan =
      read_image_bgr(std::string(INKFLOW_SOURCE_DIR) + "/samples/lanying_lake/lanying_lake_01.jpg");
  cv::resize(scan, scan, {1920, 1212}, 0, 0, cv::INTER_AREA);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < 30; ++t) {
    cv::Mat f = scan.clone();
    const cv::Rect band(400, 380, 800, 280);
    cv::Mat moved;
    cv::warpAffine(scan(band), moved, cv::Matx23d(1, 0, t, 0, 1, 0), band.size(), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT);
    moved.copyTo(f(band));
    frames.push_back(f);
  }
  VideoOptions options;
  options.preset = presets[state.range(0)];
  const std::string path =
      (std::filesystem::temp_directory_path() / "inkflow_bench_encode.mp4").string();
  for (auto _ : state) {
    VideoWriter w(path, VideoFormat::kH264, {1920, 1212, 30, 30, false}, options);
    for (const cv::Mat& f : frames) w.write(f);
    w.finish();
  }
  std::filesystem::remove(path);
  state.SetLabel(options.preset);
}
BENCHMARK(BM_EncodeH264)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
