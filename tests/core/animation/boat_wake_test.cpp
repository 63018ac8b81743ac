// Dynamic objects (TVCG 2016 Sec. 5.1): a boat on its path pushes the water
// and the strokes part around it.
#include "core/animation/boat_wake.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/animation/test_scenes.h"

namespace inkflow {
namespace {

const Rect kRegion{0, 0, 480, 320};

Boat crossing_boat() {
  Boat b;
  b.path = {{240, -30}, {240, 350}};  // straight down across the stream
  b.speed = 1.5;
  b.radius = 18;
  b.painted_centre = {240, -30};  // off the region at frame 0
  return b;
}

TEST(BoatMotion, StartsAtItsPaintedPlaceAndMovesAlongThePath) {
  Boat b;
  b.path = {{100, 100}, {300, 100}, {300, 200}};
  b.speed = 2;
  b.painted_centre = {150, 104};  // 4 px off the path
  const BoatMotion m(b, 0, 10);
  const BoatPose p0 = m.at(0);
  EXPECT_NEAR(p0.centre.x, 150, 1e-9);
  EXPECT_NEAR(p0.centre.y, 104, 1e-9);
  EXPECT_NEAR(norm(p0.offset), 0, 1e-9);
  const BoatPose p = m.at(50);  // 100 px on: at (250, 104)
  EXPECT_NEAR(p.centre.x, 250, 1e-9);
  EXPECT_NEAR(p.centre.y, 104, 1e-9);
  EXPECT_NEAR(p.velocity.x, 2, 1e-9);
  EXPECT_NEAR(p.opacity, 1, 1e-9);
  // Round the corner and on to the end: 150 px to the corner + 100 after = 125 frames.
  const BoatPose end = m.at(124.999);
  EXPECT_NEAR(end.centre.y, 204, 1e-2);
  EXPECT_LT(end.opacity, 0.01);            // an open path fades out at its end...
  EXPECT_LT(m.at(125.001).opacity, 0.01);  // ... and in again at its start
  EXPECT_NEAR(m.at(125.001).centre.x, 100, 0.01);
  EXPECT_NEAR(m.trip_frames(), 150, 1e-9);
}

TEST(BoatMotion, WaitsForItsStartAndStopsAtTheEndWithoutLoop) {
  Boat b;
  b.path = {{0, 0}, {100, 0}};
  b.speed = 1;
  b.painted_centre = {20, 0};
  b.start = 30;
  b.loop = false;
  const BoatMotion m(b, 0, 10);
  EXPECT_NEAR(m.at(29).centre.x, 20, 1e-9);
  EXPECT_NEAR(norm(m.at(29).velocity), 0, 1e-9);
  EXPECT_NEAR(m.at(40).centre.x, 30, 1e-9);
  EXPECT_NEAR(m.at(40).velocity.x, 1, 1e-9);
  EXPECT_NEAR(m.at(500).centre.x, 100, 1e-9);  // stopped at the end...
  EXPECT_NEAR(norm(m.at(500).velocity), 0, 1e-9);
  EXPECT_LT(m.at(500).opacity, 1e-9);  // ... where the open path fades it out
  // In a looping animation it loops from frame 0, before it as well.
  const BoatMotion looped(b, 200, 10);
  EXPECT_NEAR(looped.at(10).centre.x, 20 + 10 * looped.speed(), 1e-9);
  EXPECT_NEAR(looped.at(-10).centre.x, looped.at(190).centre.x, 1e-9);
}

TEST(BoatMotion, ALoopHoldsAWholeNumberOfTrips) {
  Boat b;
  b.path = {{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 0}};  // closed: no fading
  b.speed = 1.1;                                              // 364 frames a trip
  b.painted_centre = {30, 0};
  const BoatMotion m(b, 300, 10);
  EXPECT_NEAR(m.speed(), 400.0 / 300, 1e-9);
  for (double f : {0.0, 17.5, 123.0}) {
    EXPECT_NEAR(m.at(f).centre.x, m.at(f + 300).centre.x, 1e-6);
    EXPECT_NEAR(m.at(f).centre.y, m.at(f + 300).centre.y, 1e-6);
    EXPECT_NEAR(m.at(f).opacity, 1, 1e-9);
  }
}

/// Tracers on a 4 px lattice (where the steady flow brings the water):
/// how many end up within r of c once displaced by the wake.
int tracers_within(const BoatWake& w, const Vec2& c, double r, bool displaced) {
  int n = 0;
  for (double y = 2; y < kRegion.height; y += 4)
    for (double x = 2; x < kRegion.width; x += 4) {
      Vec2 q{x, y};
      if (displaced) q += w.displacement(q);
      n += distance(q, c) < r;
    }
  return n;
}

TEST(BoatWake, StrokesPartAroundTheBoatAndCloseBehindIt) {
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  BoatWake w(field, {}, {crossing_boat()}, 0);
  w.advance_to(170);  // the boat is at y = 225, 1.5 px per frame downward
  const BoatPose p = w.pose(0, 170);
  ASSERT_NEAR(p.centre.y, 225, 1e-6);
  ASSERT_NEAR(p.opacity, 1, 1e-9);
  // Inside the boat: the water was pushed out of its way.
  const int without = tracers_within(w, p.centre, 0.7 * 18, false);
  const int with = tracers_within(w, p.centre, 0.7 * 18, true);
  std::printf("tracers within 0.7 R of the boat: %d without the wake, %d with it\n", without, with);
  EXPECT_LT(with, 0.35 * without);
  // Ahead of the boat the water is pushed forward and aside.
  const Vec2 ahead = w.displacement(p.centre + Vec2{0, 24});
  const Vec2 left = w.displacement(p.centre + Vec2{-24, 0}),
             right = w.displacement(p.centre + Vec2{24, 0});
  std::printf("D ahead (%.2f, %.2f), left (%.2f, %.2f), right (%.2f, %.2f)\n", ahead.x, ahead.y,
              left.x, left.y, right.x, right.y);
  EXPECT_GT(ahead.y, 1.0);
  EXPECT_LT(left.x, -1.0);
  EXPECT_GT(right.x, 1.0);
  // Far from the boat and its track the water is undisturbed.
  double far = 0;
  for (double y = 10; y < 310; y += 10)
    for (double x : {20.0, 60.0, 440.0}) far = std::max(far, norm(w.displacement({x, y})));
  std::printf("largest |D| 160 px or more from the track: %.3f px\n", far);
  EXPECT_LT(far, 1.0);
  // The wake is incompressible: displaced tracers keep their density (the
  // map p -> p + D(p) preserves area) away from the boat's footprint.
  double worst = 0;
  int cells = 0;
  double sum = 0;
  for (double y = 8; y < 312; y += 4)
    for (double x = 8; x < 472; x += 4) {
      if (distance({x, y}, p.centre) < 2 * 18) continue;
      const double h = 1.0;
      const Vec2 dx = (w.displacement({x + h, y}) - w.displacement({x - h, y})) / (2 * h);
      const Vec2 dy = (w.displacement({x, y + h}) - w.displacement({x, y - h})) / (2 * h);
      const double det = (1 + dx.x) * (1 + dy.y) - dx.y * dy.x;
      worst = std::max(worst, std::abs(det - 1));
      sum += std::abs(det - 1);
      ++cells;
    }
  std::printf("area change of the displacement map: mean %.3f, worst %.3f\n", sum / cells, worst);
  EXPECT_LT(sum / cells, 0.05);
}

TEST(BoatWake, BehindTheBoatTheWaterClosesAgain) {
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  BoatWake w(field, {}, {crossing_boat()}, 0);
  w.advance_to(170);
  const Vec2 c = w.pose(0, 170).centre;
  double near = 0;
  for (double y = c.y - 40; y < c.y + 40; y += 2)
    for (double x = c.x - 40; x < c.x + 40; x += 2)
      near = std::max(near, norm(w.displacement({x, y})));
  w.advance_to(250);  // the boat is at y = 345, off the region; it passed y < 100 before frame 87
  double behind = 0;
  for (double y = 4; y < 100; y += 4)
    for (double x = 4; x < 476; x += 4) behind = std::max(behind, norm(w.displacement({x, y})));
  std::printf("|D| round the boat %.2f px; where it passed 160 frames before %.3f px at most\n",
              near, behind);
  EXPECT_LT(behind, 0.2 * near);
}

TEST(BoatWake, DeterministicAndRestartsWhenSentBack) {
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  BoatWake a(field, {}, {crossing_boat()}, 0), b(field, {}, {crossing_boat()}, 0);
  a.advance_to(120);
  b.advance_to(200);
  b.advance_to(120);  // back: restarts from frame 0
  EXPECT_EQ(b.frame(), 120);
  for (std::size_t k = 0; k < a.perturbation().size(); ++k) {
    ASSERT_EQ(a.perturbation().u[k], b.perturbation().u[k]);
    ASSERT_EQ(a.perturbation().v[k], b.perturbation().v[k]);
  }
  EXPECT_EQ(norm(a.displacement({240, 180})), norm(b.displacement({240, 180})));
}

TEST(BoatWake, ALoopedWakeLeadsBackIntoFrameZero) {
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  Boat b = crossing_boat();
  b.path = {{240, 40}, {400, 160}, {240, 280}, {80, 160}, {240, 40}};  // round the lake
  b.painted_centre = {240, 40};
  BoatWake w(field, {}, {b}, 240);
  EXPECT_GE(w.warmup_frames(), 4 * BoatWakeOptions().return_frames);
  std::vector<Vec2> first;
  double largest = 0;
  for (double y = 10; y < 310; y += 12)
    for (double x = 10; x < 470; x += 12) {
      first.push_back(w.displacement({x, y}));
      largest = std::max(largest, norm(first.back()));
    }
  w.advance_to(239);
  w.advance_to(0);  // forward round the loop
  EXPECT_EQ(w.frame(), 0);
  double jump = 0;
  std::size_t k = 0;
  for (double y = 10; y < 310; y += 12)
    for (double x = 10; x < 470; x += 12)
      jump = std::max(jump, norm(w.displacement({x, y}) - first[k++]));
  std::printf("looped wake: |D| up to %.2f px; frame 240 vs frame 0 differ by %.3f px at most\n",
              largest, jump);
  EXPECT_GT(largest, 2.0);
  EXPECT_LT(jump, 0.05 * largest);
}

TEST(BoatWake, StrokesNeverJump) {
  // Over a whole trip, the wrap (fading out and in) included, water moved by
  // the wake moves at most a little faster than the boat from frame to frame.
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  Boat b = crossing_boat();
  b.path = {{240, 20}, {240, 300}};  // both ends inside: it fades out and in there
  b.painted_centre = {240, 20};
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    b.outline.push_back({240 + 7 * std::cos(a), 20 + 16 * std::sin(a)});  // bow first
  }
  BoatWake w(field, {}, {b}, 0);
  // The water steadily at p at frame f is at p + D_f(p); at frame f + 1 it is
  // steadily at p + (0.4, 0) and really at that + D_(f+1) there: the wake's
  // own move is the difference of the two D.
  std::vector<Vec2> before;
  double worst = 0;
  for (int f = 0; f <= 240; ++f) {
    w.advance_to(f);
    std::size_t k = 0;
    std::vector<Vec2> now;
    for (double y = 3; y < 320; y += 6)
      for (double x = 3; x < 470; x += 6, ++k) {
        if (!before.empty()) {
          const double j = norm(w.displacement({x + 0.4, y}) - before[k]);
          worst = std::max(worst, j);
        }
        now.push_back(w.displacement({x, y}));
      }
    before = now;
  }
  std::printf("largest frame-to-frame move of water the wake displaces: %.2f px (boat 1.5 px)\n",
              worst);
  // Round a body moving at U the water moves aside at up to about 2 U.
  EXPECT_LT(worst, 2 * 1.5 + 0.5);
}

TEST(BoatWake, DisplacesInstancePoints) {
  const FlowGrid field = test::uniform_field(kRegion, {0.4, 0}, 96, 64);
  BoatWake w(field, {}, {crossing_boat()}, 0);
  w.advance_to(170);
  std::vector<StrokeInstance> in(1);
  in[0].skeleton = {{230, 250}, {250, 250}, {470, 10}};
  in[0].alpha = {1, 1, 1};
  const auto before = in[0].skeleton;
  w.displace(in);
  for (std::size_t k = 0; k < before.size(); ++k) {
    const Vec2 d = w.displacement(before[k]);
    EXPECT_DOUBLE_EQ(in[0].skeleton[k].x, before[k].x + d.x);
    EXPECT_DOUBLE_EQ(in[0].skeleton[k].y, before[k].y + d.y);
  }
}

}  // namespace
}  // namespace inkflow
