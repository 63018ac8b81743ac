// Skeletal strokes moved onto another painting (issue 14): a similarity of the
// stroke model itself, so both B-spline levels, the flesh and its skeletal
// coordinates stay one consistent stroke.
#include "core/transfer/stroke_transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/bspline.h"

namespace inkflow {
namespace {

/// A wavy stroke along x with a fitted skeleton path, a straight flow path
/// and a ribbon of flesh (two vertices per skeleton point).
SkeletalStroke wavy_stroke() {
  SkeletalStroke s;
  std::vector<double> arc;
  for (int k = 0; k <= 40; ++k) {
    s.skeleton.push_back({100 + 5.0 * k, 200 + 6 * std::sin(k / 4.0)});
    s.width.push_back(4 + std::sin(k / 10.0));
    s.ink.push_back(0.6);
    arc.push_back(k == 0 ? 0 : arc.back() + distance(s.skeleton[k], s.skeleton[k - 1]));
  }
  s.length = arc.back();
  s.mean_width = 4;
  s.skeleton_path = fit_bspline(s.skeleton, arc, 3, {arc[10], arc[20], arc[30]});
  s.flow_path = fit_bspline({s.skeleton.front(), s.skeleton.back()}, {0, arc.back()}, 1, {});
  for (int k = 0; k <= 40; ++k)
    for (int side : {-1, 1}) {
      s.flesh.vertices.push_back(s.skeleton[k] + Vec2(0, side * s.width[k] / 2));
      s.flesh.uv.push_back({s.flesh.vertices.back().x / 640, s.flesh.vertices.back().y / 480});
      s.flesh.skeletal.push_back({arc[k], side * s.width[k] / 2});
    }
  for (int k = 0; k < 40; ++k)
    s.flesh.triangles.push_back({2 * k, 2 * k + 1, 2 * k + 2}),
        s.flesh.triangles.push_back({2 * k + 1, 2 * k + 3, 2 * k + 2});
  s.oscillation = {0.01, 6, 2};
  return s;
}

double flesh_area(const StrokeFlesh& f) {
  double a = 0;
  for (const auto& t : f.triangles) {
    const Vec2 p = f.vertices[t[0]], q = f.vertices[t[1]], r = f.vertices[t[2]];
    a += std::abs((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x)) / 2;
  }
  return a;
}

TEST(StrokeTransform, TheWholeStrokeModelMovesAsOne) {
  const SkeletalStroke s = wavy_stroke();
  Similarity t;
  t.about = {200, 200};
  t.to = {900, 350};
  t.scale = 0.85;
  t.angle_deg = 30;
  const cv::Size target(1200, 800);
  const SkeletalStroke m = transform_stroke(s, t, target);
  ASSERT_EQ(m.skeleton.size(), s.skeleton.size());
  for (std::size_t k = 0; k < s.skeleton.size(); ++k) {
    EXPECT_LT(distance(m.skeleton[k], t.apply(s.skeleton[k])), 1e-9);
    EXPECT_NEAR(m.width[k], 0.85 * s.width[k], 1e-12);
  }
  // Both B-spline levels: the moved curve at the scaled parameter is the
  // original curve's point moved.
  for (const auto& [a, b] :
       {std::pair{&s.skeleton_path, &m.skeleton_path}, std::pair{&s.flow_path, &m.flow_path}})
    for (int k = 0; k <= 20; ++k) {
      const double u = a->t_min() + (a->t_max() - a->t_min()) * k / 20;
      EXPECT_LT(distance(b->evaluate(0.85 * u), t.apply(a->evaluate(u))), 1e-9);
    }
  // Arc length along the moved skeleton is the scaled arc length.
  double arc = 0;
  for (std::size_t k = 1; k < m.skeleton.size(); ++k)
    arc += distance(m.skeleton[k], m.skeleton[k - 1]);
  EXPECT_NEAR(arc, 0.85 * s.length, 1e-9);
  EXPECT_NEAR(m.length, 0.85 * s.length, 1e-12);
  EXPECT_NEAR(m.flesh.skeletal.back().x, 0.85 * s.flesh.skeletal.back().x, 1e-12);
  // The flesh: its area scales by the square, its texture coordinates index
  // the target where its vertices lie.
  EXPECT_NEAR(flesh_area(m.flesh), 0.85 * 0.85 * flesh_area(s.flesh), 1e-6);
  for (std::size_t k = 0; k < m.flesh.vertices.size(); ++k) {
    EXPECT_NEAR(m.flesh.uv[k].x * target.width, m.flesh.vertices[k].x, 1e-9);
    EXPECT_NEAR(m.flesh.uv[k].y * target.height, m.flesh.vertices[k].y, 1e-9);
  }
  EXPECT_NEAR(m.oscillation.magnitude, 0.85 * 6, 1e-12);
  EXPECT_NEAR(m.oscillation.frequency * m.length, s.oscillation.frequency * s.length, 1e-12);
  EXPECT_EQ(m.ink, s.ink);
  EXPECT_EQ(m.flesh.triangles, s.flesh.triangles);
}

TEST(StrokeTransform, APositiveAngleTurnsClockwiseOnScreen) {
  Similarity t;
  t.angle_deg = 90;
  const Vec2 d = t.apply_direction({1, 0});  // x right, y down: right turns to down
  EXPECT_NEAR(d.x, 0, 1e-12);
  EXPECT_NEAR(d.y, 1, 1e-12);
  t.about = {10, 10};
  t.to = {50, 60};
  EXPECT_LT(distance(t.apply({10, 10}), Vec2(50, 60)), 1e-12);
}

}  // namespace
}  // namespace inkflow
