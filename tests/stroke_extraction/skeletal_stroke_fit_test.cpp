// Two-level skeletal strokes: oscillation, flow path, flesh and its deformation.
#include "stroke_extraction/skeletal_stroke_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace inkflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

Polyline wave(double length, double waves, double amp) {
  Polyline l;
  for (double x = 0; x <= length; x += 2.0)
    l.push_back({50 + x, 100 + amp * std::sin(2 * kPi * waves * x / length)});
  return l;
}

TEST(SkeletalStrokeFit, OscillationOfAWanJinStroke) {
  const Polyline skel = wave(200, 3, 4.0);
  const std::vector<double> w(skel.size(), 3.0), ink(skel.size(), 0.7);
  const SkeletalStroke s = fit_skeletal_stroke(skel, w, ink, 0.1, 400, 300);
  EXPECT_EQ(s.flow_path.degree, 3);
  EXPECT_EQ(s.flow_path.control_points.size(), 5u);
  // The 5-point flow path cannot follow 3 waves, so the skeleton oscillates about it.
  EXPECT_NEAR(s.oscillation.waves, 3.0, 0.6);
  EXPECT_NEAR(s.oscillation.magnitude, 4.0, 1.2);
  EXPECT_NEAR(s.length, polyline_length(skel), 1e-9);
  EXPECT_NEAR(s.mean_width, 3.0, 1e-9);
  EXPECT_NEAR(s.dry_brush_ratio, 0.1, 1e-12);
  // The skeleton path follows the skeleton closely.
  for (std::size_t i = 0; i < skel.size(); i += 5) {
    const Vec2 p = s.skeleton_path.evaluate(s.length * i / (skel.size() - 1));
    EXPECT_LT(distance(p, skel[i]), 1.0);
  }
}

TEST(SkeletalStrokeFit, ShortStrokeGetsAStraightFlowPath) {
  const Polyline skel = wave(40, 1, 2.0);
  const std::vector<double> w(skel.size(), 4.0), ink(skel.size(), 0.5);
  SkeletalStrokeOptions o;
  o.t_stroke = 60;
  const SkeletalStroke s = fit_skeletal_stroke(skel, w, ink, 0.0, 400, 300, o);
  EXPECT_EQ(s.flow_path.degree, 1);
  ASSERT_EQ(s.flow_path.control_points.size(), 2u);
  EXPECT_NEAR(s.flow_path.control_points[0].x, 50, 1.0);
  EXPECT_NEAR(s.flow_path.control_points[1].x, 90, 1.0);
  EXPECT_NEAR(s.oscillation.waves, 1.0, 0.5);
}

TEST(SkeletalStrokeFit, ConnectionPointsByRdp) {
  const Polyline skel{{0, 0}, {10, 0}, {20, 0}, {30, 0}, {30, 10}, {30, 20}, {30, 30}};
  const std::vector<double> w(skel.size(), 2.0), ink(skel.size(), 0.5);
  const SkeletalStroke s = fit_skeletal_stroke(skel, w, ink, 0.0, 100, 100);
  EXPECT_EQ(s.connection_points, (std::vector<int>{0, 3, 6}));
}

TEST(SkeletalStrokeFit, FleshDeformsAlongAMovedSkeleton) {
  const Polyline skel = wave(120, 1.5, 3.0);
  const std::vector<double> w(skel.size(), 4.0), ink(skel.size(), 0.5);
  const SkeletalStroke s = fit_skeletal_stroke(skel, w, ink, 0.0, 400, 300);
  // Re-deforming along the original skeleton gives back the mesh.
  const auto same = deform_flesh(s.flesh, s.skeleton);
  for (std::size_t i = 0; i < same.size(); ++i)
    EXPECT_LT(distance(same[i], s.flesh.vertices[i]), 0.6);
  // Translating the skeleton translates the flesh; every vertex keeps its offset.
  Polyline moved = s.skeleton;
  for (auto& p : moved) p += Vec2{15, -7};
  const auto shifted = deform_flesh(s.flesh, moved);
  for (std::size_t i = 0; i < shifted.size(); ++i) {
    EXPECT_NEAR(shifted[i].x, same[i].x + 15, 1e-9);
    EXPECT_NEAR(shifted[i].y, same[i].y - 7, 1e-9);
  }
  for (std::size_t i = 0; i < s.flesh.uv.size(); ++i) {
    EXPECT_NEAR(s.flesh.uv[i].x, (s.flesh.vertices[i].x + 0.5) / 400, 1e-12);
    EXPECT_NEAR(std::abs(s.flesh.skeletal[i].y), 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace inkflow
