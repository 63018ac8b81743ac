// The flow editor (issue 17): one UI frame at 1280 x 720 on this machine's
// GL (llvmpipe without a GPU) with the panels open and the LIC overlay, next
// to the in-run reference of the bare painting (no panels, no overlay) in the
// same process; and one live field update while a scribble drags (256²
// grid, warm, capped at the editor's drag steps) and the full one on release.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "app/pipeline/edit_pipeline.h"
#include "core/synth/synthetic_painting.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/flow_editor.h"

namespace inkflow {
namespace {

struct EditBench {
  test::SyntheticProject sp;
  std::unique_ptr<EditSession> session;
};

EditBench& edit_bench() {
  static EditBench b = [] {
    SynthOptions o;
    o.seed = 41;
    o.strokes = 60;
    EditBench e{test::write_synthetic_project(o, "inkflow_edit_bench"), nullptr};
    NullProgress np;
    e.session = pipeline::open_edit_session(e.sp.project, e.sp.file, np);
    e.session->view(e.sp.project);  // strokes, water and stage 1 cached
    return e;
  }();
  return b;
}

/// Median frame time of a 60-frame headless run (its first 10 frames, with
/// the first field and the textures, left out).
void editor_frames(benchmark::State& state, bool bare, const char* overlay) {
  EditBench& b = edit_bench();
  for (auto _ : state) {
    FlowEditorOptions o;
    o.headless = true;
    o.max_frames = 60;
    o.bare = bare;
    EditorEvent e;
    e.kind = EditorEvent::Kind::kPanel, e.panel = "overlay", e.value = overlay;
    o.script = {e};
    const FlowEditorReport r = run_flow_editor(*b.session, o);
    std::vector<double> t(r.frame_seconds.begin() + 10, r.frame_seconds.end());
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    state.SetIterationTime(t[t.size() / 2]);
    state.counters["fps"] = 1.0 / t[t.size() / 2];
  }
}

void BM_EditorFramePanelsLic(benchmark::State& state) {
  editor_frames(state, false, "lic");
}
BENCHMARK(BM_EditorFramePanelsLic)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);
void BM_EditorFramePanelsParticles(benchmark::State& state) {
  editor_frames(state, false, "particles");
}
BENCHMARK(BM_EditorFramePanelsParticles)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(3);
/// The in-run reference: the bare painting, no panels, no overlay.
void BM_EditorFrameBare(benchmark::State& state) {
  editor_frames(state, true, "none");
}
BENCHMARK(BM_EditorFrameBare)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

/// One live update while a scribble drags (warm, the editor's 40 steps), then
/// the full field on release.
void field_update(benchmark::State& state, int steps) {
  EditBench& b = edit_bench();
  const Rect r = b.sp.painting.truth.flow_region;
  Project p = b.sp.project;
  p.field.nx = p.field.ny = 256;
  b.session->view(p);
  double k = 0;
  for (auto _ : state) {
    Project q = p;
    k = k > 100 ? 0 : k + 7;  // the drag grows a little each update
    q.scribbles = {{{{r.x + 0.3 * r.width, r.y + 0.3 * r.height},
                     {r.x + 0.3 * r.width + k, r.y + 0.6 * r.height}},
                    2.0,
                    12}};
    benchmark::DoNotOptimize(b.session->view(q, true, steps));
  }
}
void BM_EditorFieldUpdateDragging(benchmark::State& state) {
  field_update(state, 40);
}
BENCHMARK(BM_EditorFieldUpdateDragging)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_EditorFieldUpdateReleased(benchmark::State& state) {
  field_update(state, -1);
}
BENCHMARK(BM_EditorFieldUpdateReleased)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace inkflow
