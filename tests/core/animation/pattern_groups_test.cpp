// Stroke pattern groups (TVCG 2016 Sec. 4.4) and snake advection (Eq. 2).
#include "core/animation/pattern_groups.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/animation/group_picture.h"
#include "core/animation/snake_advection.h"
#include "tests/core/animation/test_scenes.h"

namespace inkflow {
namespace {

FlowGrid uniform(const Rect& r, const Vec2& v) {
  return test::uniform_field(r, v);
}
SkeletalStroke line(int id, Vec2 a, Vec2 b) {
  return test::line_stroke(id, a, b);
}

TEST(SnakeAdvection, HeadFollowsTheFieldAndTheRestFollowsTheHead) {
  const FlowGrid f = uniform({0, 0, 640, 480}, {2, 0});
  Polyline p = orient_downstream({{300, 100}, {250, 100}, {200, 100}}, f);
  ASSERT_EQ(p.back().x, 300);  // reversed: the head is downstream
  p = advect_snake(p, f, 50);
  EXPECT_NEAR(p[0].x, 250, 1e-9);
  EXPECT_NEAR(p[1].x, 300, 1e-9);
  EXPECT_NEAR(p[2].x, 350, 1e-9);
  EXPECT_NEAR(p[2].y, 100, 1e-9);
  const Polyline half = advect_snake_partial(p, f, 50, 0.5);
  EXPECT_NEAR(half[2].x, 375, 1e-9);
}

TEST(PatternGroups, StrokesGroupRoundTheMainStrokeOfTheirLane) {
  const FlowGrid f = uniform({0, 0, 640, 480}, {1, 0});
  std::vector<SkeletalStroke> s;
  // Lane A (y ~ 100): a long main stroke, a long follower upstream, short decorations.
  s.push_back(line(0, {300, 100}, {500, 100}));  // main A (200 px)
  s.push_back(line(1, {60, 104}, {190, 104}));   // upstream, meets A when advected: transition
  s.push_back(line(2, {320, 96}, {350, 96}));    // on A: decoration
  // Lane B (y ~ 320).
  s.push_back(line(3, {100, 320}, {260, 320}));  // main B (160 px)
  s.push_back(line(4, {150, 316}, {175, 316}));  // decoration of B
  s.push_back(line(5, {30, 324}, {55, 324}));    // upstream of B: decoration
  // A stroke drawn right to left is the same stroke: orientation comes from the field.
  s.push_back(line(6, {240, 98}, {210, 98}));
  // A whirl stroke, kept apart.
  s.push_back(line(7, {400, 400}, {420, 420}));
  CirculatingRegion whirl;
  whirl.centre = {410, 410};
  whirl.radius = 30;
  whirl.strokes = {7};
  const PatternGroups g = group_strokes(s, f, {whirl});
  ASSERT_EQ(g.groups.size(), 2u);
  EXPECT_EQ(g.groups[0].main, 0);
  EXPECT_EQ(g.groups[1].main, 3);
  for (int k : {1, 2, 6}) EXPECT_EQ(g.group_of[k], 0) << k;
  for (int k : {4, 5}) EXPECT_EQ(g.group_of[k], 1) << k;
  EXPECT_EQ(g.group_of[7], -1);
  EXPECT_NE(std::find(g.groups[0].transition.begin(), g.groups[0].transition.end(), 1),
            g.groups[0].transition.end());
  EXPECT_NE(std::find(g.groups[0].decoration.begin(), g.groups[0].decoration.end(), 2),
            g.groups[0].decoration.end());
  ASSERT_EQ(g.circulating.size(), 1u);
  EXPECT_EQ(g.circulating[0].strokes, std::vector<int>{7});
}

TEST(PatternGroups, UngroupedStrokesJoinTheBestMatchingMain) {
  const FlowGrid f = uniform({0, 0, 640, 480}, {1, 0});
  std::vector<SkeletalStroke> s;
  s.push_back(line(0, {100, 100}, {400, 100}));
  s.push_back(line(1, {100, 300}, {400, 300}));
  // Downstream of both mains (never meets them): joins the nearer one.
  s.push_back(line(2, {500, 280}, {540, 280}));
  const PatternGroups g = group_strokes(s, f, {});
  ASSERT_EQ(g.groups.size(), 2u);
  EXPECT_EQ(g.group_of[2], 1);
}

TEST(GroupPicture, EveryGroupIdIsLabelledWhereNoOtherLabelIs) {
  // Twelve stacked lanes 14 px apart: their middles' labels would collide.
  const FlowGrid f = uniform({0, 0, 640, 480}, {1, 0});
  std::vector<SkeletalStroke> s;
  PatternGroups g;
  for (int k = 0; k < 12; ++k) {
    s.push_back(line(k, {100, 100.0 + 14 * k}, {400, 100.0 + 14 * k}));
    StrokeGroup sg;
    sg.main = k;
    g.groups.push_back(sg);
  }
  g.group_of.assign(s.size(), -1);
  const cv::Mat painting(480, 640, CV_8UC3, cv::Scalar(230, 235, 240));
  const cv::Mat pic = render_group_picture(painting, s, g, f);
  const auto labels = group_labels(s, g, pic.size(), 1.0);
  ASSERT_EQ(labels.size(), 12u);
  const cv::Rect whole(0, 0, pic.cols, pic.rows);
  for (std::size_t a = 0; a < labels.size(); ++a) {
    EXPECT_EQ(labels[a].group, static_cast<int>(a));
    EXPECT_EQ((labels[a].box & whole), labels[a].box) << "label " << a << " leaves the picture";
    for (std::size_t b = a + 1; b < labels.size(); ++b)
      EXPECT_EQ((labels[a].box & labels[b].box).area(), 0) << a << " and " << b << " overlap";
    // The id is drawn there: dark text on the white box.
    cv::Mat grey;
    cv::cvtColor(pic(labels[a].box), grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey < 80), 5) << "label " << a;
    EXPECT_GT(cv::countNonZero(grey > 240), labels[a].box.area() / 3) << "label " << a;
  }
}

TEST(RegistrationError, RigidInvariantAndShapeSensitive) {
  Polyline arc, moved, straight;
  for (int k = 0; k <= 20; ++k) {
    const double a = 0.08 * k;
    arc.push_back({100 + 50 * std::sin(a), 100 + 50 * (1 - std::cos(a))});
    moved.push_back({arc.back().y + 300, -arc.back().x + 400});  // rotated 90 degrees, shifted
    straight.push_back({100.0 + 4 * k, 100.0});
  }
  EXPECT_LT(registration_error(arc, moved), 1e-6);
  EXPECT_GT(registration_error(arc, straight), 2.0);
  // A short piece of the main stroke fits it exactly somewhere along it.
  const Polyline piece(arc.begin() + 5, arc.begin() + 12);
  EXPECT_LT(registration_error(piece, arc), 0.5);
}

}  // namespace
}  // namespace inkflow
