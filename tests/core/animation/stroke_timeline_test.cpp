// Group timing and stroke animation (TVCG 2016 Sec. 5.4, 5.5): tracks follow
// the field and stop at obstacles; frame 0 is the painting; no popping; the
// ink density holds; loops close.
#include "core/animation/stroke_timeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/animation/test_scenes.h"

namespace inkflow {
namespace {

FlowGrid uniform(const Rect& r, const Vec2& v) {
  return test::uniform_field(r, v, 80, 60);
}
SkeletalStroke line(int id, Vec2 a, Vec2 b) {
  return test::line_stroke(id, a, b, 20);
}

TEST(StrokeTrack, FollowsTheFieldAndStopsAtObstacles) {
  const FlowGrid f = uniform({0, 0, 800, 600}, {1.5, 0});
  std::vector<unsigned char> blocked(f.size(), 0);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 60; i < 64; ++i) blocked[f.index(i, j)] = 1;  // a wall at x = 600..640
  const StrokeTrack t = build_stroke_track({{200, 300}, {260, 300}}, f, blocked);
  EXPECT_LT(t.t_min(), -50);
  EXPECT_GT(t.t_max(), 50);
  EXPECT_NEAR(t.at(0)[1].x, 260, 1e-9);
  EXPECT_NEAR(t.at(20)[1].x, 290, 1e-6);  // 20 frames at 1.5 px/frame
  EXPECT_NEAR(t.at(-20)[0].x, 170, 1e-6);
  for (const auto& p : t.steps) EXPECT_LT(p.back().x, 600.0);  // never into the wall
  EXPECT_GE(t.steps.front().front().x, 0.0);                   // nor off the region
}

struct Scene {
  std::vector<SkeletalStroke> strokes;
  PatternGroups groups;
  FlowGrid field = uniform({0, 0, 800, 600}, {1, 0.1});
  Scene() {
    strokes.push_back(line(0, {100, 100}, {300, 120}));
    strokes.push_back(line(1, {350, 300}, {420, 307}));
    strokes.push_back(line(2, {500, 450}, {540, 454}));
    groups = group_strokes(strokes, field, {});
  }
};

TEST(StrokeTimeline, FrameZeroIsThePaintingAndNothingPops) {
  const Scene sc;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {});
  // Frame 0: every stroke once, at its painted place, at full ink.
  const auto f0 = tl.at(0);
  ASSERT_EQ(f0.size(), sc.strokes.size());
  for (const auto& in : f0) {
    const auto& s = sc.strokes[in.stroke];
    for (std::size_t k = 0; k < s.skeleton.size(); ++k) {
      EXPECT_LT(distance(in.skeleton[k], s.skeleton[k]), 0.5);
      EXPECT_DOUBLE_EQ(in.alpha[k], 1.0);
    }
  }
  // Alpha of every instance point changes by at most 1/10 per frame (instances
  // are matched by stroke and by continuity of position).
  auto key = [](const StrokeInstance& in) { return in.stroke; };
  std::vector<std::vector<StrokeInstance>> frames;
  for (int t = 0; t < 900; ++t) frames.push_back(tl.at(t));
  for (int t = 1; t < 900; ++t)
    for (const auto& cur : frames[t]) {
      // The previous frame's instance of the same stroke nearest in position.
      const StrokeInstance* prev = nullptr;
      double best = 1e30;
      for (const auto& p : frames[t - 1])
        if (key(p) == key(cur)) {
          const double d = distance(p.skeleton[0], cur.skeleton[0]);
          if (d < best) best = d, prev = &p;
        }
      if (!prev || best > 5.0) {
        // A newly placed instance starts faintly.
        for (double a : cur.alpha) EXPECT_LE(a, 0.1) << "frame " << t;
        continue;
      }
      for (std::size_t k = 0; k < cur.alpha.size(); ++k)
        EXPECT_LE(std::abs(cur.alpha[k] - prev->alpha[k]), 0.1 + 1e-9) << "frame " << t;
    }
}

TEST(StrokeTimeline, StrokesMoveWithTheFieldAndDensityHolds) {
  const Scene sc;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {});
  // Ink "mass" (alpha summed over skeleton points) stays near the painting's
  // once the start-up hold is over.
  double painted = 0;
  for (const auto& s : sc.strokes) painted += s.skeleton.size();
  double lo = 1e30, hi = 0;
  for (int t = 400; t < 1800; t += 5) {
    double m = 0;
    for (const auto& in : tl.at(t))
      for (double a : in.alpha) m += a;
    lo = std::min(lo, m), hi = std::max(hi, m);
  }
  EXPECT_GT(lo, 0.45 * painted);
  EXPECT_LT(hi, 1.3 * painted);
  // Motion: the skeleton of instance A moves along +x (the field) over time.
  const auto a = tl.at(10), b = tl.at(20);
  ASSERT_FALSE(a.empty());
  const Vec2 d = b[0].skeleton[10] - a[0].skeleton[10];
  EXPECT_GT(d.x, 5.0);
  EXPECT_LT(std::abs(std::atan2(d.y, d.x) - std::atan2(0.1, 1.0)), 0.2);
}

TEST(StrokeTimeline, LoopingClosesExactly) {
  const Scene sc;
  TimelineOptions o;
  o.loop_frames = 300;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, o);
  const auto a = tl.at(0), b = tl.at(300);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].alpha.size(); ++k) {
      EXPECT_NEAR(a[i].alpha[k], b[i].alpha[k], 1e-6);
      EXPECT_LT(distance(a[i].skeleton[k], b[i].skeleton[k]), 1e-6);
    }
}

}  // namespace
}  // namespace inkflow
