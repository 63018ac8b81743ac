// The interactive editor (issue 17, "Measured"), headless (EGL) and driven
// by scripts of mouse, key and panel events as `inkflow view --edit
// --script` plays them: a scribble changes the field in the cells it
// crosses within one update and only near them; a placed whirl has its
// centre within 2 px and the asked sense; undo restores the project byte
// for byte; the screenshot shows the whirl where it was placed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "app/pipeline/edit_pipeline.h"
#include "core/image_io.h"
#include "tests/fixtures/synthetic_project.h"
#include "walkthrough/flow_editor.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Editing {
  test::SyntheticProject sp;
  std::unique_ptr<EditSession> session;
};

Editing open_synthetic(const std::string& folder) {
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  Editing e{test::write_synthetic_project(o, folder), nullptr};
  NullProgress np;
  e.session = pipeline::open_edit_session(e.sp.project, e.sp.file, np);
  return e;
}

EditorEvent panel(int frame, const std::string& name, nlohmann::json value = {}) {
  EditorEvent e;
  e.frame = frame, e.kind = EditorEvent::Kind::kPanel, e.panel = name, e.value = std::move(value);
  return e;
}
EditorEvent mouse(int frame, EditorEvent::Kind kind, const Vec2& at, bool in_painting = true) {
  EditorEvent e;
  e.frame = frame, e.kind = kind, e.position = at, e.in_painting = in_painting;
  return e;
}
EditorEvent key(int frame, const std::string& k, bool ctrl) {
  EditorEvent e;
  e.frame = frame, e.kind = EditorEvent::Kind::kKey, e.key = k, e.ctrl = ctrl;
  return e;
}

/// A drag from a along the points, one frame each, released at the last.
void drag(std::vector<EditorEvent>& s, int& frame, const Polyline& points,
          bool in_painting = true) {
  using K = EditorEvent::Kind;
  s.push_back(mouse(frame++, K::kMouseDown, points.front(), in_painting));
  for (std::size_t k = 1; k + 1 < points.size(); ++k)
    s.push_back(mouse(frame++, K::kMouseMove, points[k], in_painting));
  s.push_back(mouse(frame++, K::kMouseUp, points.back(), in_painting));
}

FlowEditorReport run(EditSession& session, std::vector<EditorEvent> script, int& frame) {
  script.push_back(panel(frame++, "quit"));
  FlowEditorOptions o;
  o.headless = true;
  o.max_frames = frame + 5;
  o.script = std::move(script);
  return run_flow_editor(session, o);
}

/// Distance from p to the segment ab.
double to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return norm(p - (a + d * t));
}

TEST(FlowEditor, AScribbleChangesTheFieldWhereItCrossesWithinOneUpdateAndOnlyNearIt) {
  Editing e = open_synthetic("inkflow_edit_scribble");
  const FlowGrid before = e.session->view(e.sp.project).field.field;
  const Rect r = e.sp.painting.truth.flow_region;
  // Straight down, across the stream (which runs along +x).
  const Vec2 a{r.x + 0.45 * r.width, r.y + 0.3 * r.height};
  const Vec2 b{r.x + 0.45 * r.width, r.y + 0.7 * r.height};
  Polyline points;
  for (int k = 0; k <= 8; ++k) points.push_back(a + (b - a) * (k / 8.0));
  std::vector<EditorEvent> s = {panel(0, "tool", "scribble")};
  int frame = 2;
  drag(s, frame, points);
  const FlowEditorReport rep = run(*e.session, s, frame);
  ASSERT_EQ(e.session->history().project().scribbles.size(), 1u);
  const Scribble sc = e.session->history().project().scribbles[0];
  const FlowGrid& after = rep.field;
  ASSERT_EQ(after.size(), before.size());
  // Cells the scribble crosses (within half its radius, away from its
  // ends) now run along it; cells far from it (beyond 5 radii) hardly change.
  double along = 0, along_before = 0, far_change = 0, far_speed = 0;
  int near = 0, far = 0;
  for (int j = 0; j < after.ny; ++j)
    for (int i = 0; i < after.nx; ++i) {
      const Vec2 c = after.cell_centre(i, j);
      const double d = to_segment(c, a, b);
      const Vec2 v1 = after.at(i, j), v0 = before.at(i, j);
      if (d < 0.5 * sc.radius && c.y > a.y + sc.radius && c.y < b.y - sc.radius) {
        along += norm(v1) > 0 ? v1.y / norm(v1) : 0;
        along_before += norm(v0) > 0 ? v0.y / norm(v0) : 0;
        ++near;
      } else if (d > 5 * sc.radius) {
        far_change += norm(v1 - v0);
        far_speed += norm(v0);
        ++far;
      }
    }
  ASSERT_GT(near, 20);
  along /= near, along_before /= near;
  std::printf(
      "scribble: %d cells crossed: cos to the scribble %.3f (before %.3f); %d far cells: "
      "change %.4f of their speed; %d updates, mean %.1f ms\n",
      near, along, along_before, far, far_change / far_speed, rep.updates,
      1000 * rep.update_seconds / rep.updates);
  EXPECT_GT(along, 0.9);
  EXPECT_LT(std::abs(along_before), 0.5);
  EXPECT_LT(far_change / far_speed, 0.1);
}

/// Where the field's speed is least within reach of c (bilinear, 0.25 px steps).
Vec2 slowest_point(const FlowGrid& f, const Vec2& c, double reach) {
  Vec2 best = c;
  double least = 1e300;
  for (double y = -reach; y <= reach; y += 0.25)
    for (double x = -reach; x <= reach; x += 0.25) {
      if (x * x + y * y > reach * reach) continue;
      const double s = norm(f.sample(c + Vec2{x, y}));
      if (s < least) least = s, best = c + Vec2{x, y};
    }
  return best;
}

/// The field's circulation round a circle (y down: > 0 turns clockwise on screen).
double circulation(const FlowGrid& f, const Vec2& c, double radius) {
  double sum = 0;
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * M_PI * k / 64;
    const Vec2 tangent{-std::sin(t), std::cos(t)};  // the clockwise sense on screen
    sum += dot(f.sample(c + Vec2{std::cos(t), std::sin(t)} * radius), tangent);
  }
  return sum / 64;
}

TEST(FlowEditor, APlacedWhirlHasItsCentreWithinTwoPixelsAndTheAskedSense) {
  Editing e = open_synthetic("inkflow_edit_whirl");
  const Rect r = e.sp.painting.truth.flow_region;
  // Two centres in open water: far from the obstacles.
  const cv::Mat obstacles = e.session->view(e.sp.project).obstacles;
  cv::Mat free_px, dist;
  cv::compare(obstacles, 0, free_px, cv::CMP_EQ);
  cv::distanceTransform(free_px, dist, cv::DIST_L2, 5);
  std::vector<Vec2> centres;
  for (int y = r.y + 60; y < r.y + r.height - 60 && centres.size() < 2; y += 7)
    for (int x = r.x + 60; x < r.x + r.width - 60 && centres.size() < 2; x += 7)
      if (dist.at<float>(y, x) > 70 &&
          (centres.empty() || norm(centres[0] - Vec2{1.0 * x, 1.0 * y}) > 150))
        centres.push_back({x + 0.3, y + 0.6});  // off the pixel grid
  ASSERT_EQ(centres.size(), 2u);
  std::vector<EditorEvent> s = {panel(0, "tool", "whirl")};
  int frame = 2;
  // The first turns counter-clockwise on screen (y down: its angle falls).
  Polyline ccw;
  for (int k = 0; k <= 6; ++k) {
    const double t = -M_PI / 2 * k / 6;
    ccw.push_back(centres[0] + Vec2{std::cos(t), std::sin(t)} * 30.0);
  }
  ccw.insert(ccw.begin(), centres[0]);
  drag(s, frame, ccw);
  // The second: the panel's clockwise and a straight drag for its radius.
  s.push_back(panel(frame++, "spin", "clockwise"));
  drag(s, frame, {centres[1], centres[1] + Vec2{15, 0}, centres[1] + Vec2{30, 0}});
  const FlowEditorReport rep = run(*e.session, s, frame);
  const auto& whirls = e.session->history().project().whirls;
  ASSERT_EQ(whirls.size(), 2u);
  EXPECT_EQ(whirls[0].spin, -1);
  EXPECT_EQ(whirls[1].spin, 1);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(whirls[k].radius, 30, 1e-6);
    const Vec2 slow = slowest_point(rep.field, centres[k], 15);
    const double sense = circulation(rep.field, centres[k], 15);
    std::printf(
        "whirl %d at (%.1f, %.1f): centre found at (%.2f, %.2f), %.2f px off; "
        "circulation %+.3f px/frame (asked %s)\n",
        k, centres[k].x, centres[k].y, slow.x, slow.y, norm(slow - centres[k]), sense,
        whirls[k].spin > 0 ? "clockwise" : "counter-clockwise");
    EXPECT_LE(norm(slow - centres[k]), 2.0);
    EXPECT_GT(sense * whirls[k].spin, 0.05);
  }
}

TEST(FlowEditor, UndoRestoresTheProjectByteForByteAndRedoBringsTheEditsBack) {
  Editing e = open_synthetic("inkflow_edit_undo");
  const std::string original = bytes_of(e.sp.file);
  const Rect r = e.sp.painting.truth.flow_region;
  const Vec2 c{r.x + 0.5 * r.width, r.y + 0.5 * r.height};
  std::vector<EditorEvent> s;
  int frame = 1;
  int edits = 0;
  s.push_back(panel(frame++, "tool", "scribble"));
  drag(s, frame, {c, c + Vec2{20, 10}, c + Vec2{60, 20}}), ++edits;
  s.push_back(panel(frame++, "tool", "radiant"));
  drag(s, frame, {c + Vec2{-80, 0}, c + Vec2{-50, 0}}), ++edits;
  s.push_back(panel(frame++, "tool", "rectangle"));
  drag(s, frame, {c + Vec2{-100, 40}, c + Vec2{-70, 60}, c + Vec2{-40, 90}}), ++edits;
  s.push_back(panel(frame++, "tool", "freeze"));
  drag(s, frame, {c + Vec2{0, 60}, c + Vec2{30, 60}}), ++edits;
  s.push_back(panel(frame++, "tool", "obstacle"));
  drag(s, frame, {c + Vec2{0, -60}, c + Vec2{30, -60}}), ++edits;
  s.push_back(panel(frame++, "tensor", false)), ++edits;
  s.push_back(panel(frame++, "speed", 1.5)), ++edits;
  for (int k = 0; k < edits; ++k) s.push_back(key(frame++, "z", true));
  s.push_back(key(frame++, "s", true));
  FlowEditorReport rep = run(*e.session, s, frame);
  EXPECT_EQ(rep.saves, 1);
  EXPECT_EQ(bytes_of(e.sp.file), original);
  // Redo every edit and save: the file holds them, and reads back the same.
  std::vector<EditorEvent> again;
  frame = 1;
  for (int k = 0; k < edits; ++k) again.push_back(key(frame++, "y", true));
  again.push_back(panel(frame++, "save"));
  rep = run(*e.session, again, frame);
  const Project p = read_project(e.sp.file);
  EXPECT_EQ(p.scribbles.size(), 1u);
  ASSERT_EQ(p.whirls.size(), 1u);
  EXPECT_TRUE(p.whirls[0].radiant);
  EXPECT_EQ(p.regions.size(), 2u);
  EXPECT_EQ(p.freeze_brush.size(), 1u);
  EXPECT_EQ(p.obstacle_brush.size(), 1u);
  EXPECT_FALSE(p.field.tensor_smoothing);
  EXPECT_DOUBLE_EQ(p.field.speed, 1.5);
  EXPECT_EQ(p.to_json().dump(), e.session->history().project().to_json().dump());
  EXPECT_NE(bytes_of(e.sp.file), original);
}

TEST(FlowEditor, TheScreenshotShowsTheWhirlWhereItWasPlacedOverTheDarkenedOutside) {
  Editing e = open_synthetic("inkflow_edit_shot");
  const std::string shot = (fs::temp_directory_path() / "inkflow_edit_shot" / "shot.png").string();
  std::vector<EditorEvent> s = {panel(0, "tool", "whirl"), panel(1, "overlay", "none")};
  int frame = 2;
  // Window pixels: the ring is centred at (640, 360) with a radius of 60.
  drag(s, frame, {{640, 360}, {670, 360}, {700, 360}}, false);
  EditorEvent sh;
  sh.frame = frame++, sh.kind = EditorEvent::Kind::kScreenshot, sh.path = shot;
  s.push_back(sh);
  run(*e.session, s, frame);
  ASSERT_EQ(e.session->history().project().whirls.size(), 1u);
  const cv::Mat img = read_image_bgr(shot);
  ASSERT_EQ(img.cols, 1280);
  double sx = 0, sy = 0, sd = 0;
  int n = 0;
  for (int y = 250; y < 470; ++y)
    for (int x = 530; x < 750; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p[2] > 230 && p[1] > 200 && p[0] < 60) sx += x, sy += y, ++n;
    }
  ASSERT_GT(n, 200);
  sx /= n, sy /= n;
  for (int y = 250; y < 470; ++y)
    for (int x = 530; x < 750; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p[2] > 230 && p[1] > 200 && p[0] < 60) sd += std::hypot(x - 640.0, y - 360.0);
    }
  std::printf("whirl ring: %d pixels, centred at (%.1f, %.1f), mean radius %.1f px\n", n, sx, sy,
              sd / n);
  EXPECT_NEAR(sx, 640, 3);
  EXPECT_NEAR(sy, 360, 3);
  EXPECT_NEAR(sd / n, 60, 4);
  // The panels are drawn over the painting (ImGui's dark window at the top left).
  const cv::Vec3b panel_px = img.at<cv::Vec3b>(60, 200);
  EXPECT_LT(panel_px[0] + panel_px[1] + panel_px[2], 3 * 60);
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

TEST(FlowEditor, PlayShowsThePaintingAtFrameZeroAndThenTheWaterMoving) {
  Editing e = open_synthetic("inkflow_edit_play");
  const fs::path dir = fs::temp_directory_path() / "inkflow_edit_play";
  const std::string before = (dir / "before.png").string(), at0 = (dir / "at0.png").string(),
                    later = (dir / "later.png").string();
  auto shot = [](int frame, const std::string& path) {
    EditorEvent s;
    s.frame = frame, s.kind = EditorEvent::Kind::kScreenshot, s.path = path;
    return s;
  };
  std::vector<EditorEvent> s = {shot(1, before), panel(2, "play", true), shot(2, at0),
                                shot(62, later)};
  FlowEditorOptions o;
  o.headless = true;
  o.bare = true;  // the painting (or its water) alone
  o.max_frames = 64;
  o.script = s;
  const std::string file = e.sp.file;
  o.animate = [file](const Project& p) { return pipeline::editor_animation(p, file, 0, 1, 30); };
  run_flow_editor(*e.session, o);
  const cv::Mat b = read_image_bgr(before), z = read_image_bgr(at0), l = read_image_bgr(later);
  cv::Mat d0, d1;
  cv::absdiff(b, z, d0);
  cv::absdiff(z, l, d1);
  const cv::Scalar m0 = cv::mean(d0), m1 = cv::mean(d1);
  cv::Mat moved;
  cv::transform(d1, moved, cv::Matx13f(1, 1, 1));
  const int n = cv::countNonZero(moved > 30);
  std::printf(
      "play: frame 0 vs the painting %.3f grey (mean abs); frame 60 vs frame 0 %.3f grey, "
      "%d pixels by more than 10 a channel\n",
      (m0[0] + m0[1] + m0[2]) / 3, (m1[0] + m1[1] + m1[2]) / 3, n);
  EXPECT_LT((m0[0] + m0[1] + m0[2]) / 3, 0.5);
  EXPECT_GT(n, 300);
}

}  // namespace
}  // namespace inkflow

#include "app/pipeline/transfer_pipeline.h"
#include "walkthrough/transfer_editor.h"

namespace inkflow {
namespace {

/// The bundled samples: Lan Ying's ripple groups onto Xie Shichen's bare lake.
TEST(TransferEditor, PlacesPickedGroupsLiveAndWritesWhatTheTransferCommandWrites) {
  const std::string root = INKFLOW_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / "inkflow_edit_transfer";
  fs::create_directories(dir);
  const std::string from = root + "/samples/lanying_lake/project.json";
  const std::string to = root + "/samples/xieshichen_lake/xieshichen_lake_01.jpg";
  const std::string out = (dir / "edited.json").string();
  NullProgress np;
  const TransferEditInputs in = pipeline::transfer_edit_inputs(from, to, out, np);
  ASSERT_GE(in.tiles.size(), 2u);
  using K = EditorEvent::Kind;
  std::vector<EditorEvent> s = {panel(1, "group", 0), panel(2, "group", 1)};
  int frame = 3;
  // Click to place at (700, 400); drag the place to (800, 450); scale, turn, write.
  drag(s, frame, {{700, 400}, {700, 400}});
  drag(s, frame, {{700, 400}, {750, 430}, {800, 450}});
  s.push_back(panel(frame++, "scale", 0.9));
  s.push_back(panel(frame++, "angle", 10));
  s.push_back(panel(frame++, "write"));
  // Then undo the angle, the scale and the move: the place is back where it was clicked.
  for (int k = 0; k < 3; ++k) s.push_back(key(frame++, "z", true));
  s.push_back(panel(frame++, "quit"));
  FlowEditorOptions o;
  o.headless = true;
  o.max_frames = frame + 5;
  o.script = s;
  const TransferEditReport rep = run_transfer_editor(in, o);
  EXPECT_EQ(rep.writes, 1);
  EXPECT_EQ(rep.groups, (std::vector<int>{0, 1}));
  ASSERT_EQ(rep.places.size(), 1u);
  EXPECT_NEAR(rep.places[0].at.x, 700, 1e-6);
  EXPECT_NEAR(rep.places[0].at.y, 400, 1e-6);
  EXPECT_DOUBLE_EQ(rep.places[0].scale, 1.0);
  // The command with the same groups and place writes the same project and composite.
  pipeline::TransferRequest rq;
  rq.from = from, rq.to = to, rq.groups = {0, 1};
  rq.places = {{{800, 450}, 0.9, 10, "800,450,0.9,10"}};
  rq.out = (dir / "command.json").string();
  pipeline::run_transfer(rq, np);
  const Project a = read_project(out), b = read_project(rq.out);
  EXPECT_EQ(a.transfer["placements"].dump(), b.transfer["placements"].dump());
  EXPECT_EQ(a.transfer["groups"].dump(), b.transfer["groups"].dump());
  const cv::Mat ca = read_image_bgr((dir / "edited_painting.png").string());
  const cv::Mat cb = read_image_bgr((dir / "command_painting.png").string());
  cv::Mat d;
  cv::absdiff(ca, cb, d);
  double most = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &most);
  // The live preview at the written place was that composite too.
  const cv::Mat live = in.preview({0, 1}, {{{800, 450}, 0.9, 10}});
  cv::Mat dl;
  cv::absdiff(live, cb, dl);
  double live_most = 0;
  cv::minMaxLoc(dl.reshape(1), nullptr, &live_most);
  cv::Mat changed;
  cv::absdiff(cb, in.target, changed);
  std::printf(
      "transfer editor: %zu groups, composite vs the command's: max %.0f grey, live preview "
      "vs it: max %.0f; %d target pixels changed by the blend; %d previews\n",
      in.tiles.size(), most, live_most, cv::countNonZero(changed.reshape(1) > 3), rep.run.updates);
  EXPECT_EQ(most, 0);
  EXPECT_EQ(live_most, 0);
  EXPECT_GT(cv::countNonZero(changed.reshape(1) > 3), 500);
  (void)K::kMouseDown;
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

TEST(FlowEditor, ARectanglesCornerAndAPolygonsVertexDragAndUndo) {
  Editing e = open_synthetic("inkflow_edit_vertex");
  const Rect r0 = e.sp.project.regions.at(0);
  const Vec2 c{r0.x + 0.5 * r0.width, r0.y + 0.5 * r0.height};
  std::vector<EditorEvent> s = {panel(0, "tool", "polygon")};
  int frame = 1;
  // A triangle by clicks and Enter, then its first vertex dragged 20 px left.
  using K = EditorEvent::Kind;
  const Polyline tri = {c + Vec2{-60, -40}, c + Vec2{40, -40}, c + Vec2{0, 40}};
  for (const Vec2& v : tri) {
    s.push_back(mouse(frame++, K::kMouseDown, v));
    s.push_back(mouse(frame++, K::kMouseUp, v));
  }
  s.push_back(key(frame++, "enter", false));
  drag(s, frame, {tri[0], tri[0] + Vec2{-10, 0}, tri[0] + Vec2{-20, 0}});
  // The project's rectangle: its bottom-right corner dragged in by (30, 20).
  s.push_back(panel(frame++, "tool", "rectangle"));
  const Vec2 br{1.0 * (r0.x + r0.width), 1.0 * (r0.y + r0.height)};
  drag(s, frame, {br, br - Vec2{15, 10}, br - Vec2{30, 20}});
  const FlowEditorReport rep = run(*e.session, s, frame);
  const Project& p = e.session->history().project();
  ASSERT_EQ(p.polygons.size(), 1u);
  EXPECT_NEAR(p.polygons[0][0].x, tri[0].x - 20, 0.01);
  EXPECT_NEAR(p.polygons[0][0].y, tri[0].y, 0.01);
  ASSERT_EQ(p.regions.size(), 1u);
  EXPECT_EQ(p.regions[0].x, r0.x);
  EXPECT_EQ(p.regions[0].y, r0.y);
  EXPECT_NEAR(p.regions[0].width, r0.width - 30, 1);
  EXPECT_NEAR(p.regions[0].height, r0.height - 20, 1);
  EXPECT_EQ(e.session->history().undo_label(), "flow rectangle edited");
  ASSERT_TRUE(e.session->history().undo());
  EXPECT_EQ(e.session->history().project().regions[0], r0);
  EXPECT_EQ(e.session->history().undo_label(), "flow polygon edited");
  (void)rep;
}

}  // namespace
}  // namespace inkflow
