// Group timing and stroke animation (TVCG 2016 Sec. 5.4, 5.5): tracks follow
// the field and stop at obstacles; frame 0 is the painting; no popping; the
// ink density holds; loops close.
#include "core/animation/stroke_timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/core/animation/pop_check.h"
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

// A long stroke's step is its control spacing (here 150 px). Its head goes
// as far as the way is free, part-way through the last step, and no step
// jumps a thin wall (issue 11: Lan Ying's widest band, scanned at 1.25 times
// the size, could not take one whole step and stayed still).
TEST(StrokeTrack, TheLastStepGoesPartWayAndNoStepJumpsAWall) {
  const FlowGrid f = uniform({0, 0, 800, 600}, {1.5, 0});
  std::vector<unsigned char> blocked(f.size(), 0);
  for (int j = 0; j < f.ny; ++j) blocked[f.index(50, j)] = 1;  // a 10-px wall at x = 500..510
  const StrokeTrack t = build_stroke_track({{100, 300}, {250, 300}, {400, 300}}, f, blocked);
  double head = 0;
  for (const auto& p : t.steps) head = std::max(head, p.back().x);
  EXPECT_LT(head, 500.0);  // never through the wall
  EXPECT_GT(head, 490.0);  // but up to it: 90 px, where a whole step is 150
  EXPECT_NEAR(t.t_max(), (head - 400.0) / 1.5, 1e-6);
  // The other points went the same part of the way to their successors.
  EXPECT_NEAR(t.steps.back()[1].x - 250.0, head - 400.0, 1e-6);
  // Checked only at whole steps, the head jumps the wall.
  StrokeTrackOptions whole;
  whole.sub_step = 1000;
  const StrokeTrack w = build_stroke_track({{100, 300}, {250, 300}, {400, 300}}, f, blocked, whole);
  EXPECT_GT(w.steps.back().back().x, 510.0);
}

double mean_radius(const Polyline& p, const Vec2& c) {
  double r = 0;
  for (const Vec2& q : p) r += distance(q, c);
  return r / p.size();
}

/// An arc of radius r round c from angle a0 to a1 (radians), as a stroke.
SkeletalStroke arc_stroke(int id, const Vec2& c, double r, double a0, double a1) {
  SkeletalStroke s;
  s.id = id;
  for (int k = 0; k <= 20; ++k) {
    const double a = a0 + (a1 - a0) * k / 20.0;
    s.skeleton.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  s.length = polyline_length(s.skeleton);
  return s;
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
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, {});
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
  test::expect_no_pops(tl, 900);
}

TEST(StrokeTimeline, StrokesMoveWithTheFieldAndDensityHolds) {
  const Scene sc;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, {});
  // Ink "mass" (alpha summed over skeleton points) stays near the painting's
  // from frame 0 on; averaged over time it is the painting's.
  double painted = 0;
  for (const auto& s : sc.strokes) painted += s.skeleton.size();
  double lo = 1e30, hi = 0, sum = 0;
  int n = 0;
  for (int t = 0; t < 1800; ++t) {
    double m = 0;
    for (const auto& in : tl.at(t))
      for (double a : in.alpha) m += a;
    lo = std::min(lo, m), hi = std::max(hi, m), sum += m, ++n;
  }
  std::printf("alpha mass over 1800 frames / painted: min %.3f max %.3f mean %.3f\n", lo / painted,
              hi / painted, sum / n / painted);
  EXPECT_GT(lo, 0.9 * painted);
  EXPECT_LT(hi, 1.1 * painted);
  EXPECT_NEAR(sum / n, painted, 0.05 * painted);
  // Motion: every instance moves with the field, (1, 0.1) px/frame: 10 frames
  // later the same activation is 10 px further along it.
  int matched = 0;
  for (int t = 100; t < 1000; t += 100) {
    const auto a = tl.at(t), b = tl.at(t + 10);
    for (const auto& in : a)
      for (const auto& nx : b) {
        if (nx.stroke != in.stroke) continue;
        const Vec2 d = nx.skeleton[10] - in.skeleton[10];
        if (norm(d) > 15) continue;  // another activation
        EXPECT_NEAR(d.x, 10.0, 1.0) << "frame " << t;
        EXPECT_LT(std::abs(std::atan2(d.y, d.x) - std::atan2(0.1, 1.0)), 0.1) << "frame " << t;
        ++matched;
      }
  }
  EXPECT_GT(matched, 20);
}

TEST(StrokeTimeline, LoopingClosesExactly) {
  const Scene sc;
  TimelineOptions o;
  o.loop_frames = 300;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, {}, o);
  const auto a = tl.at(0), b = tl.at(300);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].alpha.size(); ++k) {
      EXPECT_NEAR(a[i].alpha[k], b[i].alpha[k], 1e-6);
      EXPECT_LT(distance(a[i].skeleton[k], b[i].skeleton[k]), 1e-6);
    }
}

TEST(DestinedRegions, StrokesStayInTheirRegionAndPassThroughPairedValves) {
  const FlowGrid f = uniform({0, 0, 800, 600}, {1, 0});
  // Group 0 at x 100..200, group 1 downstream at x 400..500, group 2 beside
  // group 0 (y 400); all on one lane of the flow.
  const std::vector<SkeletalStroke> strokes = {line(0, {100, 300}, {200, 300}),
                                               line(1, {400, 300}, {500, 300}),
                                               line(2, {110, 420}, {210, 420})};
  PatternGroups groups;
  groups.groups = {{0, {}, {}}, {1, {}, {}}, {2, {}, {}}};
  groups.group_of = {0, 1, 2};
  DestinedRegionOptions o;
  const auto regions = destined_regions(strokes, groups, f, {}, o);
  ASSERT_EQ(regions.size(), 3u);
  EXPECT_NEAR(regions[0].flow_out().x, 200 + o.o_forward, 1e-9);
  EXPECT_NEAR(regions[0].flow_in().x, 100 - o.o_forward, 1e-9);
  EXPECT_EQ(regions[0].successor, 1);   // its flow-out valve opens into group 1's region
  EXPECT_EQ(regions[1].successor, -1);  // nothing downstream
  EXPECT_EQ(regions[2].successor, -1);  // group 0 is beside it, not downstream
  const StrokeTimeline tl(strokes, groups, f, {}, {});
  ASSERT_EQ(tl.motion(0), StrokeMotion::kStream);
  // Group 0's stroke passes on through group 1's region and leaves at its end;
  // group 1's and group 2's strokes stop at their own flow-out valves.
  const double end0 = tl.track(0).steps.back().back().x;
  EXPECT_GT(end0, regions[1].flow_in().x + 100);
  EXPECT_LE(end0, regions[1].flow_out().x + 1.0);
  EXPECT_LE(tl.track(1).steps.back().back().x, regions[1].flow_out().x + 1.0);
  EXPECT_LE(tl.track(2).steps.back().back().x, regions[2].flow_out().x + 1.0);
  // (within one snake step: this stroke has two control points 100 px apart)
  EXPECT_GT(tl.track(2).steps.back().back().x, regions[2].flow_out().x - 100.0 - 1e-9);
  // Placement: no track starts upstream of its own region's flow-in valve.
  for (int k = 0; k < 3; ++k)
    EXPECT_GE(tl.track(k).steps.front().front().x, regions[k].flow_in().x - 1.0);
}

/// A 100 x 75 field over 800 x 600 px, f(offset from c) at each cell centre.
template <class F>
FlowGrid centred_field(const Vec2& c, F f) {
  FlowGrid field(100, 75, {0, 0, 800, 600});
  for (int j = 0; j < field.ny; ++j)
    for (int i = 0; i < field.nx; ++i) field.set(i, j, f(field.cell_centre(i, j) - c));
  return field;
}

/// A whirl: rigid rotation round (400, 300) at 0.012 rad/frame.
struct WhirlScene {
  Vec2 c{400, 300};
  std::vector<SkeletalStroke> strokes;
  PatternGroups groups;
  std::vector<CirculatingRegion> regions;
  FlowGrid field;
  WhirlScene() {
    field = centred_field(c, [](const Vec2& d) { return Vec2{-d.y, d.x} * 0.012; });
    strokes = {arc_stroke(0, c, 40, 0.0, 0.9), arc_stroke(1, c, 75, 2.0, 2.6)};
    CirculatingRegion r;
    r.centre = c, r.radius = 100, r.strokes = {0, 1};
    regions = {r};
    groups.group_of = {-1, -1};
    groups.circulating = {{0, false, {0, 1}}};
  }
};

TEST(StrokeTimeline, WhirlStrokesCirculateOnClosedTracks) {
  const WhirlScene sc;
  TimelineOptions o;
  o.swap_probability = 0.3;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, sc.regions, o);
  ASSERT_EQ(tl.closed_tracks().size(), 1u);
  const auto& tracks = tl.closed_tracks()[0];
  ASSERT_GE(tracks.size(), 5u);
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    // Closed circles round the centre, one round in 2 pi / 0.012 frames.
    for (const Vec2& p : tracks[j].points) EXPECT_NEAR(distance(p, sc.c), tracks[j].radius, 1.0);
    EXPECT_NEAR(tracks[j].period, 2 * M_PI / 0.012, 0.03 * 2 * M_PI / 0.012);
    if (j > 0) {
      EXPECT_GE(tracks[j].radius - tracks[j - 1].radius, o.whirl.min_spacing - 1e-9);
    }
  }
  EXPECT_EQ(tl.motion(0), StrokeMotion::kWhirl);
  EXPECT_EQ(tl.motion(1), StrokeMotion::kWhirl);
  // Instances stay on tracks (their own or a neighbour) and turn with the whirl.
  int swapped = 0, home = 0;
  for (int t = 20; t < 3000; t += 7) {
    for (const auto& in : tl.at(t)) {
      if (in.stroke != 0) continue;
      const double r = mean_radius(in.skeleton, sc.c);
      EXPECT_NEAR(r, 40, 2 * (tracks[1].radius - tracks[0].radius) + 3) << "frame " << t;
      (std::abs(r - 40) > 3 ? swapped : home) += 1;
    }
  }
  EXPECT_GT(swapped, 0);
  EXPECT_GT(home, swapped);
  // Turning: each instance on its home track moves round by 0.012 rad per frame.
  int matched = 0;
  for (int t = 100; t < 1000; t += 50) {
    const auto now = tl.at(t), later = tl.at(t + 5);
    for (const auto& in : now) {
      if (in.stroke != 0 || std::abs(mean_radius(in.skeleton, sc.c) - 40) > 3) continue;  // home
      const Vec2 h0 = in.skeleton.back() - sc.c;
      for (const auto& nx : later) {
        if (nx.stroke != 0 || distance(nx.skeleton.back(), in.skeleton.back()) > 3) continue;
        const Vec2 h1 = nx.skeleton.back() - sc.c;
        EXPECT_NEAR(std::atan2(cross(h0, h1), dot(h0, h1)), 0.06, 0.01)
            << "frame " << t << " radius " << norm(h0) << " -> " << norm(h1) << " at "
            << std::atan2(h0.y, h0.x);
        ++matched;
      }
    }
  }
  EXPECT_GT(matched, 10);
  test::expect_no_pops(tl, 900);
}

/// Ripples: a radial field from (400, 300) at 0.5 px/frame, three ripple strokes.
struct RippleScene {
  Vec2 c{400, 300};
  std::vector<SkeletalStroke> strokes;
  PatternGroups groups;
  std::vector<CirculatingRegion> regions;
  FlowGrid field;
  RippleScene() {
    field = centred_field(c, [](const Vec2& d) { return normalized(d) * 0.5; });
    strokes = {arc_stroke(0, c, 20, -0.6, 0.6), arc_stroke(1, c, 45, -0.6, 0.6),
               arc_stroke(2, c, 70, -0.6, 0.6)};
    CirculatingRegion r;
    r.centre = c, r.radius = 100, r.radiant = true, r.strokes = {0, 1, 2};
    regions = {r};
    groups.group_of = {-1, -1, -1};
    groups.circulating = {{0, true, {0, 1, 2}}};
  }
};

TEST(StrokeTimeline, RipplesSpreadFromTheCentreAndFadeAtTheBoundary) {
  const RippleScene sc;
  const StrokeTimeline tl(sc.strokes, sc.groups, sc.field, {}, sc.regions);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(tl.motion(k), StrokeMotion::kRipple);
  double max_r = 0, max_r_inner = 0;
  int seen_inner_small = 0;
  for (int t = 40; t < 1200; ++t)
    for (const auto& in : tl.at(t)) {
      const double r = mean_radius(in.skeleton, sc.c);
      max_r = std::max(max_r, r);
      if (in.stroke == 0) {
        max_r_inner = std::max(max_r_inner, r);
        if (r < 10) ++seen_inner_small;  // waves start at the centre
      }
      if (r > 95) {
        EXPECT_LE(in.alpha[0], 0.25) << "frame " << t << " radius " << r;
      }
    }
  EXPECT_GT(seen_inner_small, 0);
  EXPECT_LT(max_r_inner, 45.0 + 1e-6);  // the innermost stroke hands over at the next radius
  EXPECT_GT(max_r, 90.0);               // and the outermost travels on to the boundary
  // One wave grows: the outermost instance at t is further out at t + 10.
  auto outer = [&](int t) {
    double best = 0;
    for (const auto& in : tl.at(t))
      if (in.stroke == 2) best = std::max(best, mean_radius(in.skeleton, sc.c));
    return best;
  };
  int grew = 0;
  for (int t = 100; t < 400; t += 10) grew += outer(t + 2) > outer(t);
  EXPECT_GT(grew, 20);
  test::expect_no_pops(tl, 900);
}

}  // namespace
}  // namespace inkflow
