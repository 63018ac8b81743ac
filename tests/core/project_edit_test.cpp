// The editor's model without GL (issue 17): undo and redo through
// ProjectHistory, gestures to scribbles and whirls, mask brushes, the new
// project keys read back as written (and refused when bad), and the field's
// hand edits: FieldBuilder cold equals build_field, warm settles to it, a
// hand-placed whirl joins with "whirls": "none", frozen water stands still,
// the global speed scales every velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/brush_mask.h"
#include "core/edit_gestures.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/project.h"
#include "core/project_history.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

TEST(ProjectHistory, UndoAndRedoStepThroughTheEditsAndSkipEditsThatChangeNothing) {
  Project p;
  p.painting = "p.png";
  ProjectHistory h(p);
  EXPECT_FALSE(h.modified());
  h.apply("speed", [](Project& q) { q.field.speed = 2; });
  h.apply("nothing", [](Project&) {});
  h.apply("whirl", [](Project& q) { q.whirls.push_back({{10, 20}, 30, -1, false, {}}); });
  EXPECT_TRUE(h.modified());
  EXPECT_EQ(h.undo_label(), "whirl");
  ASSERT_TRUE(h.undo());
  EXPECT_TRUE(h.project().whirls.empty());
  EXPECT_EQ(h.redo_label(), "whirl");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.project().to_json().dump(), p.to_json().dump());
  EXPECT_FALSE(h.modified());
  EXPECT_FALSE(h.undo());
  ASSERT_TRUE(h.redo());
  EXPECT_DOUBLE_EQ(h.project().field.speed, 2);
  // A new edit clears what could be redone.
  h.apply("tensor", [](Project& q) { q.field.tensor_smoothing = false; });
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.undo_label(), "tensor");
}

TEST(EditGestures, AScribbleRunsAlongTheDragAtItsSpeedAndAClickIsNone) {
  std::vector<DragSample> d;
  for (int k = 0; k <= 10; ++k) d.push_back({{100.0 + 6 * k, 50.0}, k / 30.0});  // 180 px/s
  const auto s = scribble_from_drag(d);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->path.size(), 2u);  // a straight drag simplifies to its ends
  EXPECT_NEAR(s->speed, 180.0 / 60, 1e-9);
  EXPECT_FALSE(scribble_from_drag({{{5, 5}, 0}, {{5.5, 5}, 0.1}}).has_value());
  // Too fast: capped (CFL-style).
  EXPECT_DOUBLE_EQ(scribble_from_drag({{{0, 0}, 0}, {{600, 0}, 0.1}})->speed, 8);
}

TEST(EditGestures, AWhirlsRadiusIsTheDragsReachAndItsSpinTheWayItTurns) {
  const Vec2 c{100, 100};
  Polyline clockwise, counter;
  for (int k = 0; k <= 8; ++k) {
    const double t = M_PI / 2 * k / 8;  // y down: a growing angle turns clockwise on screen
    clockwise.push_back(c + Vec2{std::cos(t), std::sin(t)} * 40.0);
    counter.push_back(c + Vec2{std::cos(-t), std::sin(-t)} * 25.0);
  }
  const CirculatingRegion a = whirl_from_drag(c, clockwise, -1, false);
  EXPECT_EQ(a.spin, 1);
  EXPECT_NEAR(a.radius, 40, 1e-9);
  const CirculatingRegion b = whirl_from_drag(c, counter, 1, false);
  EXPECT_EQ(b.spin, -1);
  // A straight drag keeps the default spin; a click gets the least radius.
  EXPECT_EQ(whirl_from_drag(c, {c, c + Vec2{30, 0}}, -1, false).spin, -1);
  EXPECT_DOUBLE_EQ(whirl_from_drag(c, {c}, 1, true, 12).radius, 12);
  EXPECT_TRUE(whirl_from_drag(c, {c}, 1, true).radiant);
}

TEST(BrushMask, PaintsTheSweptDiscAndErasesIt) {
  cv::Mat m = cv::Mat::zeros(100, 100, CV_8U);
  paint_brush(m, {{{{20, 50}, {80, 50}}, 5, false}});
  EXPECT_EQ(m.at<uchar>(50, 20), 255);
  EXPECT_EQ(m.at<uchar>(55, 50), 255);  // on the radius
  EXPECT_EQ(m.at<uchar>(56, 50), 0);
  EXPECT_EQ(m.at<uchar>(50, 86), 0);
  // The swept area of a 60 px line with radius 5: 60 * 11 + a disc.
  const int n = cv::countNonZero(m);
  EXPECT_NEAR(n, 60 * 11 + M_PI * 25, 40);
  paint_brush(m, {{{{50, 50}}, 3, true}});
  EXPECT_EQ(m.at<uchar>(50, 50), 0);
  EXPECT_EQ(m.at<uchar>(50, 54), 255);
}

std::string temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(ProjectFile, HandEditsReadBackAsWrittenAndBadOnesNameTheirKey) {
  Project p;
  p.painting = "p.png";
  p.whirls = {{{50, 60}, 20, -1, false, {}}, {{150, 60}, 25, 1, true, {}}};
  p.freeze_polygons = {{{0, 0}, {10, 0}, {10, 10}}};
  p.freeze_brush = {{{{1, 2}, {3, 4}}, 6, false}};
  p.obstacle_brush = {{{{5, 5}}, 2, true}};
  p.water_brush = {{{{7, 8}, {9, 9}}, 3, false}};
  p.field.speed = 0.5;
  const std::string file = (fs::temp_directory_path() / "inkflow_edit_keys.json").string();
  write_project(file, p);
  const Project q = read_project(file);
  EXPECT_EQ(q.to_json().dump(), p.to_json().dump());
  EXPECT_EQ(q.whirls[0].spin, -1);
  EXPECT_TRUE(q.whirls[1].radiant);
  const cv::Mat f = project_freeze_mask(q, {20, 20});
  EXPECT_EQ(f.at<uchar>(3, 5), 255);  // the polygon
  EXPECT_EQ(f.at<uchar>(4, 3), 255);  // the brush
  EXPECT_EQ(f.at<uchar>(19, 19), 0);
  const Project none = p;
  Project bare = none;
  bare.freeze_polygons.clear();
  bare.freeze_brush.clear();
  EXPECT_TRUE(project_freeze_mask(bare, {20, 20}).empty());
  auto message = [](const std::string& text) {
    try {
      read_project(temp_file("inkflow_edit_bad.json", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = R"({"inkflow_project": 1, "painting": "p.png", )";
  EXPECT_NE(
      message(head + R"("whirls": [{"centre": [1, 2], "radius": 1}]})").find("whirls/0/radius"),
      std::string::npos);
  EXPECT_NE(message(head + R"("whirls": [{"centre": [1, 2], "radius": 9, "spin": "left"}]})")
                .find("whirls/0/spin"),
            std::string::npos);
  EXPECT_NE(message(head + R"("freeze": {"brush": [{"path": [], "radius": 3}]}})")
                .find("freeze/brush/0/path"),
            std::string::npos);
  EXPECT_NE(message(head + R"("obstacles": {"brush": [{"path": [[1, 1]], "radius": -3}]}})")
                .find("obstacles/brush/0/radius"),
            std::string::npos);
  EXPECT_NE(message(head + R"("field": {"speed": 50}})").find("speed"), std::string::npos);
}

SkeletalStroke line(int id, const Vec2& a, const Vec2& b) {
  SkeletalStroke s;
  s.id = id;
  s.skeleton = {a, b};
  s.length = distance(a, b);
  s.mean_width = 3;
  s.ink_density = 0.6;
  s.flow_path.degree = 1;
  s.flow_path.knots = {0, 0, 1, 1};
  s.flow_path.control_points = {a, b};
  return s;
}

struct Lake {
  StrokeSet strokes;
  Rect region{0, 0, 320, 240};
  cv::Mat obstacles = cv::Mat::zeros(240, 320, CV_8U);
  FieldOptions options;
};

/// Ripple lines along +x over a 320 x 240 lake with a round rock.
Lake lake() {
  Lake l;
  l.strokes.image_width = 320, l.strokes.image_height = 240;
  int id = 0;
  for (int y = 30; y < 230; y += 40)
    for (int x = 20; x < 300; x += 90)
      l.strokes.strokes.push_back(line(id++, {x * 1.0, y * 1.0}, {x + 50.0, y + 4.0}));
  cv::circle(l.obstacles, {160, 120}, 18, 255, cv::FILLED);
  l.options.nx = 96, l.options.ny = 72;
  return l;
}

double max_difference(const FlowGrid& a, const FlowGrid& b) {
  double m = 0;
  for (std::size_t c = 0; c < a.size(); ++c)
    m = std::max(m, static_cast<double>(std::hypot(a.u[c] - b.u[c], a.v[c] - b.v[c])));
  return m;
}

double mean_speed(const FlowGrid& a) {
  double s = 0;
  for (std::size_t c = 0; c < a.size(); ++c) s += std::hypot(a.u[c], a.v[c]);
  return s / a.size();
}

TEST(FieldBuilder, ColdIsBuildFieldAndWarmSettlesToTheSameField) {
  const Lake l = lake();
  NullProgress np;
  FieldEdits e;
  e.scribbles = {{{{60, 200}, {120, 170}}, 1.5, 12}};
  const FieldResult direct = build_field(l.strokes, l.region, l.obstacles, e, l.options, np);
  FieldBuilder b(l.strokes, l.region, l.obstacles, l.options, np);
  const FieldResult cold = b.build(e, l.options, np);
  EXPECT_EQ(max_difference(cold.field, direct.field), 0.0);
  // Warm from a field without the scribble, to the steady state: the same
  // field within the solver's tolerance's reach.
  FieldBuilder w(l.strokes, l.region, l.obstacles, l.options, np);
  w.build({}, l.options, np);
  const FieldResult warm = w.build(e, l.options, np, true);
  std::printf("warm: %d steps (cold %d), max difference %.4f px/frame of mean speed %.3f\n",
              warm.fluid_steps, cold.fluid_steps, max_difference(warm.field, cold.field),
              mean_speed(cold.field));
  EXPECT_LE(warm.fluid_steps, cold.fluid_steps);
  EXPECT_LT(max_difference(warm.field, cold.field), 0.1 * mean_speed(cold.field) + 0.05);
  // Other stage-1 options need a new builder.
  FieldOptions other = l.options;
  other.nx = 64;
  EXPECT_FALSE(b.compatible(other));
  other = l.options;
  other.tensor_smoothing = false;
  other.speed = 3;
  EXPECT_TRUE(b.compatible(other));
}

TEST(FieldBuilder, HandWhirlsJoinFrozenWaterStandsStillAndTheSpeedScales) {
  Lake l = lake();
  l.options.whirls = false;  // "none": only the hand-placed whirl
  NullProgress np;
  FieldEdits e;
  e.whirls = {{{250, 60}, 30, -1, false, {}}};
  e.freeze = cv::Mat::zeros(240, 320, CV_8U);
  cv::rectangle(e.freeze, cv::Rect(20, 180, 80, 40), 255, cv::FILLED);
  FieldBuilder b(l.strokes, l.region, l.obstacles, l.options, np);
  const FieldResult r = b.build(e, l.options, np);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].spin, -1);
  // Counter-clockwise round the hand whirl (y down: negative circulation).
  double circ = 0;
  for (int k = 0; k < 32; ++k) {
    const double t = 2 * M_PI * k / 32;
    circ += dot(r.field.sample(Vec2{250, 60} + Vec2{std::cos(t), std::sin(t)} * 15.0),
                Vec2{-std::sin(t), std::cos(t)});
  }
  EXPECT_LT(circ / 32, -0.1);
  // Frozen cells are 0.
  for (int j = 0; j < r.field.ny; ++j)
    for (int i = 0; i < r.field.nx; ++i) {
      const Vec2 c = r.field.cell_centre(i, j);
      if (c.x > 24 && c.x < 96 && c.y > 184 && c.y < 216) {
        EXPECT_EQ(norm(r.field.at(i, j)), 0.0);
      }
    }
  FieldOptions fast = l.options;
  fast.speed = 2;
  const FieldResult f = b.build(e, fast, np);
  for (std::size_t c = 0; c < f.field.size(); ++c) {
    EXPECT_NEAR(f.field.u[c], 2 * r.field.u[c], 1e-5);
    EXPECT_NEAR(f.field.v[c], 2 * r.field.v[c], 1e-5);
  }
}

}  // namespace
}  // namespace inkflow
