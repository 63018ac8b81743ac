// The painterly editor (issue 17, "Painterly"), headless and scripted, on the
// bundled meadow: a click selects a mean-shift region and Shift+click merges
// another into it; a field kind set from the panel repaints that region and
// leaves the painting away from it as it was; vortex particles are added,
// dragged and re-weighted; undo gives the config back; Save writes it.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/paint_edit_pipeline.h"
#include "core/json_io.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

struct Meadow {
  std::string config, image;
  PaintEditInputs in;
};

Meadow meadow(const std::string& tag) {
  const std::string src = std::string(INKFLOW_SOURCE_DIR) + "/samples/bunny_meadow";
  const fs::path dir = fs::temp_directory_path() / ("inkflow_paint_edit_" + tag);
  fs::create_directories(dir);
  fs::copy_file(src + "/paint.json", dir / "paint.json", fs::copy_options::overwrite_existing);
  Meadow m;
  m.config = (dir / "paint.json").string();
  m.image = src + "/bunny_meadow.jpg";
  m.in = pipeline::paint_edit_inputs(m.config, m.image);
  return m;
}

EditorEvent at(int frame, EditorEvent::Kind k, const Vec2& p, bool shift = false) {
  EditorEvent e;
  e.frame = frame, e.kind = k, e.position = p, e.shift = shift;
  return e;
}
EditorEvent panel(int frame, const std::string& name, nlohmann::json v = {}) {
  EditorEvent e;
  e.frame = frame, e.kind = EditorEvent::Kind::kPanel, e.panel = name, e.value = std::move(v);
  return e;
}
void click(std::vector<EditorEvent>& s, int& frame, const Vec2& p, bool shift = false) {
  s.push_back(at(frame++, EditorEvent::Kind::kMouseDown, p, shift));
  s.push_back(at(frame++, EditorEvent::Kind::kMouseUp, p, shift));
}
PaintEditReport run(const PaintEditInputs& in, std::vector<EditorEvent> s, int frame) {
  s.push_back(panel(frame++, "quit"));
  FlowEditorOptions o;
  o.headless = true;
  o.max_frames = frame + 5;
  o.script = std::move(s);
  return run_paint_editor(in, o);
}

/// A pixel of mean-shift id (its segment's interior: the farthest from its edge).
Vec2 inside(const cv::Mat& segments, int id) {
  cv::Mat mask = segments == id, dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
  cv::Point best;
  cv::minMaxLoc(dist, nullptr, nullptr, nullptr, &best);
  return {static_cast<double>(best.x), static_cast<double>(best.y)};
}

TEST(PaintEditor, ASetFieldRepaintsItsRegionOnlyAndParticlesFollowTheMouse) {
  Meadow m = meadow("field");
  const PaintPreview before = m.in.render(m.in.config);
  // Region 8 (the grass, "constant" at -80 degrees) turned to 0 degrees.
  const Vec2 p = inside(m.in.segments, 8);
  std::vector<EditorEvent> s;
  int frame = 1;
  click(s, frame, p);
  s.push_back(panel(frame++, "angle", 0));
  // A particle in region 0 (the fluid sky), dragged 40 px right, then one wheel notch up.
  const Vec2 q = inside(m.in.segments, 0);
  s.push_back(panel(frame++, "tool", "particle"));
  s.push_back(panel(frame++, "strength", 800));
  click(s, frame, q);
  s.push_back(at(frame++, EditorEvent::Kind::kMouseDown, q));
  s.push_back(at(frame++, EditorEvent::Kind::kMouseMove, q + Vec2{20, 0}));
  s.push_back(at(frame++, EditorEvent::Kind::kMouseUp, q + Vec2{40, 0}));
  EditorEvent wheel = at(frame++, EditorEvent::Kind::kWheel, q + Vec2{40, 0});
  wheel.kind = EditorEvent::Kind::kMouseMove;
  s.push_back(wheel);
  wheel.kind = EditorEvent::Kind::kWheel, wheel.wheel = 1, wheel.frame = frame++;
  s.push_back(wheel);
  const PaintEditReport r = run(m.in, s, frame);
  // The grass's selector: its angle; the sky's: one particle where it was dropped.
  const RegionPaint* grass = nullptr;
  const RegionPaint* sky = nullptr;
  for (std::size_t k = 0; k < r.config.selectors.size(); ++k) {
    const auto& ids = r.config.selectors[k].ids;
    if (std::find(ids.begin(), ids.end(), 8) != ids.end()) grass = &r.config.settings[k];
    if (std::find(ids.begin(), ids.end(), 0) != ids.end()) sky = &r.config.settings[k];
  }
  ASSERT_TRUE(grass && sky);
  EXPECT_EQ(grass->angle_deg, 0);
  ASSERT_EQ(sky->vortex.particles.size(), 1u);
  EXPECT_EQ(sky->field, "vortex");
  EXPECT_NEAR(sky->vortex.particles[0].position.x, q.x + 40, 0.02);
  EXPECT_NEAR(sky->vortex.particles[0].position.y, q.y, 0.02);
  EXPECT_NEAR(sky->vortex.particles[0].strength, 880, 1e-6);
  // The painting of the angle alone: the grass changed, pixels far from
  // every changed region did not (strokes reach at most 20 px out).
  PaintConfig angle_only = m.in.config;
  for (std::size_t k = 0; k < angle_only.selectors.size(); ++k)
    if (angle_only.selectors[k].ids == std::vector<int>{8}) angle_only.settings[k].angle_deg = 0;
  const PaintPreview after = m.in.render(angle_only);
  cv::Mat diff;
  cv::absdiff(before.painting, after.painting, diff);
  cv::Mat changed;
  cv::transform(diff, changed, cv::Matx13f(1, 1, 1));
  changed = changed > 0;
  const cv::Mat region =
      before.labels == before.labels.at<int>(static_cast<int>(p.y), static_cast<int>(p.x));
  cv::Mat near;
  cv::dilate(region, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {41, 41}));
  const int in_region = cv::countNonZero(changed & region);
  const int far = cv::countNonZero(changed & ~near);
  std::printf(
      "paint editor: angle 0 on the grass: %d of its %d pixels changed, %d pixels "
      "changed farther than 20 px from it; %d paintings\n",
      in_region, cv::countNonZero(region), far, r.renders);
  EXPECT_GT(in_region, 0.3 * cv::countNonZero(region));
  EXPECT_EQ(far, 0);
  // The editor's last painting is the pipeline's painting of its config.
  const PaintPreview again = m.in.render(r.config);
  cv::Mat d2;
  cv::absdiff(again.painting, r.painting, d2);
  EXPECT_EQ(cv::countNonZero(d2.reshape(1)), 0);
}

TEST(PaintEditor, ShiftClickMergesAndUndoGivesTheConfigBackAndSaveWritesIt) {
  Meadow m = meadow("merge");
  // Two mean-shift regions no merge joins: 0 and 4.
  const Vec2 a = inside(m.in.segments, 0), b = inside(m.in.segments, 4);
  std::vector<EditorEvent> s;
  int frame = 1;
  click(s, frame, a);
  click(s, frame, b, true);
  s.push_back(panel(frame++, "save"));
  PaintEditReport r = run(m.in, s, frame);
  bool joined = false;
  for (const auto& set : r.config.merge)
    joined |= std::find(set.begin(), set.end(), 0) != set.end() &&
              std::find(set.begin(), set.end(), 4) != set.end();
  EXPECT_TRUE(joined);
  const PaintConfig saved = read_paint_config(m.config);
  EXPECT_EQ(saved.to_json().dump(), r.config.to_json().dump());
  EXPECT_EQ(r.run.saves, 1);
  // Undo in a new session from the saved file: the merge goes.
  PaintEditInputs in2 = pipeline::paint_edit_inputs(m.config, m.image);
  std::vector<EditorEvent> u;
  frame = 1;
  click(u, frame, a);
  click(u, frame, inside(in2.segments, 8), true);
  EditorEvent z;
  z.frame = frame++, z.kind = EditorEvent::Kind::kKey, z.key = "z", z.ctrl = true;
  u.push_back(z);
  r = run(in2, u, frame);
  EXPECT_EQ(r.config.to_json().dump(), saved.to_json().dump());
}

}  // namespace
}  // namespace inkflow
