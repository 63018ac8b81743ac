#include "core/synth/synthetic_painting.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace inkflow {
namespace {

TEST(SyntheticFlow, NoPenetrationThroughARock) {
  SyntheticFlow f;
  f.direction = normalized(Vec2{1, 0.3});
  f.rocks.push_back({{100, 100}, 30});
  for (int k = 0; k < 36; ++k) {
    const double a = k * 10 * 3.14159265 / 180;
    const Vec2 n{std::cos(a), std::sin(a)};
    const Vec2 v = f.velocity(Vec2{100, 100} + n * 30.001);
    EXPECT_NEAR(dot(v, n), 0.0, 1e-3) << "angle " << k * 10;
  }
  // Far away the free stream is recovered.
  const Vec2 far = f.velocity({2000, -1500});
  EXPECT_NEAR(far.x, f.direction.x, 1e-3);
  EXPECT_NEAR(far.y, f.direction.y, 1e-3);
}

TEST(SyntheticFlow, WhirlSpinConvention) {
  SyntheticFlow f;
  f.speed = 1;  // the whirl's speed scales with the stream speed
  f.direction = {1, 0};
  SynthWhirl w;
  w.centre = {0, 0};
  w.spin = 1;
  f.whirl = w;
  // spin +1: clockwise on screen (y down): at the right of the centre it moves down (+y).
  EXPECT_GT(f.whirl_velocity({w.core_radius, 0}).y, 0.0);
}

TEST(SynthPainting, DeterministicInTheSeed) {
  SynthOptions o;
  o.width = 200;
  o.height = 160;
  o.strokes = 10;
  o.seed = 5;
  const auto a = generate_synthetic_painting(o);
  const auto b = generate_synthetic_painting(o);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  o.seed = 6;
  const auto c = generate_synthetic_painting(o);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0.0);
}

TEST(SynthPainting, StrokesFollowTheFlowAndAvoidObstacles) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto p = generate_synthetic_painting(SynthOptions::dense_aged(seed));
    ASSERT_GE(p.truth.strokes.size(), 40u);
    int styles[3] = {0, 0, 0};
    for (const auto& s : p.truth.strokes) {
      ++styles[static_cast<int>(s.style)];
      ASSERT_EQ(s.centreline.size(), s.width.size());
      for (const auto& q : s.centreline)
        ASSERT_EQ(p.obstacle_mask.at<uchar>(cvRound(q.y), cvRound(q.x)), 0)
            << "stroke " << s.id << " in an obstacle";
      if (s.style == StrokeStyle::kChiuJe) continue;
      // The end-to-end chord of a streaming stroke runs along the flow at its middle.
      const Vec2 chord = normalized(s.centreline.back() - s.centreline.front());
      const Vec2 v = normalized(p.truth.flow.velocity(s.centreline[s.centreline.size() / 2]));
      EXPECT_GT(std::abs(dot(chord, v)), 0.7) << "seed " << seed << " stroke " << s.id;
    }
    EXPECT_GT(styles[0], 0);
    EXPECT_GT(styles[1], 0);
    if (p.truth.flow.whirl) {
      EXPECT_GT(styles[2], 0);
    }
  }
}

TEST(SynthPainting, WhirlSideNextToTheStreamMovesWithIt) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SynthOptions o;
    o.seed = seed;
    const auto p = generate_synthetic_painting(o);
    if (!p.truth.flow.whirl || p.truth.flow.rocks.empty()) continue;
    const auto& w = *p.truth.flow.whirl;
    // The stream side is away from the nearest rock's wake axis.
    const SynthRock* rock = &p.truth.flow.rocks[0];
    for (const auto& r : p.truth.flow.rocks)
      if (distance(r.centre, w.centre) < distance(rock->centre, w.centre)) rock = &r;
    const Vec2 n = perp(p.truth.flow.direction);
    const Vec2 side = n * (dot(w.centre - rock->centre, n) >= 0 ? 1.0 : -1.0);
    const Vec2 v = p.truth.flow.whirl_velocity(w.centre + side * w.core_radius);
    EXPECT_GT(dot(v, p.truth.flow.direction), 0.0) << "seed " << seed;
    ++checked;
  }
  EXPECT_GT(checked, 2);
}

TEST(SynthPainting, NonsenseOptionsAreInputErrors) {
  SynthOptions o;
  o.width = 10;
  EXPECT_THROW(generate_synthetic_painting(o), InputError);
  o = SynthOptions{};
  o.faded = 2;
  EXPECT_THROW(generate_synthetic_painting(o), InputError);
}

TEST(SynthTruth, ReadBackKeepsEveryStrokeValueAndRejectsUnknownStyles) {
  SynthOptions o;
  o.seed = 9;
  o.strokes = 20;
  o.dry_brush = 0.8;
  const SynthPainting p = generate_synthetic_painting(o);
  nlohmann::json j = p.truth.to_json();
  const SynthTruth back = read_synth_truth(j, "truth.json");
  ASSERT_EQ(back.strokes.size(), p.truth.strokes.size());
  int dry = 0;
  for (std::size_t k = 0; k < back.strokes.size(); ++k) {
    EXPECT_EQ(back.strokes[k].dry_brush_ratio, p.truth.strokes[k].dry_brush_ratio) << k;
    EXPECT_EQ(back.strokes[k].style, p.truth.strokes[k].style) << k;
    dry += p.truth.strokes[k].dry_brush_ratio > 0;
  }
  EXPECT_GT(dry, 0);  // the ratio is not trivially 0
  EXPECT_EQ(options_to_json(back.options), options_to_json(p.truth.options));
  j["strokes"][0]["style"] = "po-ping";
  try {
    read_synth_truth(j, "truth.json");
    FAIL() << "an unknown style was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("po-ping"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace inkflow
