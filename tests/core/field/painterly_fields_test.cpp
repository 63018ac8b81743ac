// The painterly regions' fields (issue 15): the thin-plate RBF field meets
// its control vectors and reproduces a linear field exactly; a region's
// border controls run along its border; the vortex force is the closed form
// (a positive strength turns clockwise on screen); vorticity confinement at
// ε = 8 breaks a region's flow into more than twice the centres of ε = 1;
// the hybrid blend is the RBF field at the border and the fluid inside.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/field/gradient_field.h"
#include "core/field/hybrid_field.h"
#include "core/field/painterly_fluid.h"
#include "core/field/region_rbf_field.h"
#include "core/field/singularities.h"
#include "core/field/thin_plate_rbf.h"
#include "core/field/vortex_particles.h"
#include "core/random_stream.h"

namespace inkflow {
namespace {

TEST(ThinPlateRbf, MeetsItsControlsAndReproducesALinearFieldExactly) {
  RandomStream rng(7);
  std::vector<Vec2> c;
  std::vector<double> v, lin;
  for (int k = 0; k < 40; ++k) {
    c.push_back({rng.uniform(0, 640), rng.uniform(0, 480)});
    v.push_back(rng.uniform(-1, 1));
    lin.push_back(2.0 + 0.3 * c.back().x - 0.7 * c.back().y);
  }
  const ThinPlateRbf f(c, v), g(c, lin);
  double worst = 0, worst_lin = 0, sum_w = 0;
  for (std::size_t k = 0; k < c.size(); ++k) worst = std::max(worst, std::abs(f(c[k]) - v[k]));
  for (int k = 0; k < 200; ++k) {
    const Vec2 q{rng.uniform(-100, 740), rng.uniform(-100, 580)};
    worst_lin = std::max(worst_lin, std::abs(g(q) - (2.0 + 0.3 * q.x - 0.7 * q.y)));
  }
  for (double w : g.weights()) sum_w += std::abs(w);
  std::printf("thin-plate RBF: control error %.2e, linear field error %.2e (sum |w| %.2e)\n", worst,
              worst_lin, sum_w);
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(worst_lin, 1e-6);
  EXPECT_LE(sum_w, 1e-9);  // a linear field needs no kernel at all
  EXPECT_THROW(ThinPlateRbf({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {0, 1, 2, 3}), ProcessingError);
}

TEST(RegionRbfField, BorderControlsRunAlongTheBorderWithinTheirCount) {
  cv::Mat disc = cv::Mat::zeros(400, 400, CV_8U);
  cv::circle(disc, {200, 200}, 150, cv::Scalar(255), cv::FILLED);
  RegionRbfOptions o;
  o.min_controls = 16;
  o.max_controls = 40;
  const RegionControls rc = region_border_controls(disc, o);
  double worst = 0;
  for (const auto& c : rc.controls) {
    const Vec2 r = c.position - Vec2{200, 200};
    worst = std::max(worst, std::min(angle_between_deg(c.value, perp(r)),
                                     angle_between_deg(c.value, perp(r) * -1.0)));
  }
  std::printf("disc border: %zu controls at M = %d px, worst %.1f deg off the tangent\n",
              rc.controls.size(), rc.block, worst);
  EXPECT_GE(static_cast<int>(rc.controls.size()), o.min_controls);
  EXPECT_LE(static_cast<int>(rc.controls.size()), o.max_controls);
  EXPECT_LE(worst, 10.0);
  // The field meets them at their places.
  const FlowGrid f = thin_plate_field(rc.controls, 100, 100, {0, 0, 400, 400});
  const ThinPlateRbf fx = [&] {
    std::vector<Vec2> p;
    std::vector<double> x;
    for (const auto& c : rc.controls) p.push_back(c.position), x.push_back(c.value.x);
    return ThinPlateRbf(p, x);
  }();
  for (const auto& c : rc.controls) EXPECT_NEAR(fx(c.position), c.value.x, 1e-6);
  EXPECT_EQ(f.nx, 100);
}

TEST(VortexParticles, TheForceIsTheClosedFormAndPositiveTurnsClockwise) {
  const std::vector<VortexParticle> ps{{{100, 80}, 50.0}, {{160, 120}, -30.0}};
  const double a = 4;
  RandomStream rng(3);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const Vec2 x{rng.uniform(0, 300), rng.uniform(0, 200)};
    Vec2 want{0, 0};
    for (const auto& p : ps) {
      const double dx = x.x - p.position.x, dy = x.y - p.position.y;
      const double r2 = dx * dx + dy * dy + a * a;
      want = want + Vec2{-p.strength * dy / r2, p.strength * dx / r2};
    }
    worst = std::max(worst, norm(vortex_velocity(ps, x, a) - want));
  }
  EXPECT_LE(worst, 1e-12);
  // Right of a positive vortex the flow runs down the screen (+y), below it left.
  const std::vector<VortexParticle> one{{{0, 0}, 10.0}};
  EXPECT_GT(vortex_velocity(one, {10, 0}, 1).y, 0);
  EXPECT_LT(vortex_velocity(one, {0, 10}, 1).x, 0);
  const FlowGrid f = vortex_force(ps, 30, 20, {0, 0, 300, 200}, 0.5, a);
  const Vec2 c = f.cell_centre(7, 4);
  EXPECT_NEAR(norm(f.at(7, 4) - 0.5 * vortex_velocity(ps, c, a)), 0, 1e-5);
}

int centres(const FlowGrid& f) {
  int n = 0;
  for (const auto& s : find_singularities(f, false, {}, {}))
    n += s.kind == SingularityKind::kCentre || s.kind == SingularityKind::kFocus;
  return n;
}

TEST(PainterlyFluid, VorticityEightBreaksTheFlowIntoManySmallVortices) {
  cv::Mat mask(256, 256, CV_8U, cv::Scalar(255));
  PainterlyFluidOptions o;
  o.steps = 60;
  o.epsilon = 1;
  const FlowGrid one = painterly_fluid_field(mask, 64, 64, {0, 0, 256, 256}, o);
  o.epsilon = 8;
  const FlowGrid eight = painterly_fluid_field(mask, 64, 64, {0, 0, 256, 256}, o);
  const int c1 = centres(one), c8 = centres(eight);
  std::printf("Poincare centres and foci: epsilon 1 -> %d, epsilon 8 -> %d\n", c1, c8);
  EXPECT_GT(c8, 2 * c1);
  EXPECT_GT(c1, 0);
}

TEST(PainterlyFluid, TheBorderIsABarrierWhenAsked) {
  cv::Mat mask = cv::Mat::zeros(128, 128, CV_8U);
  cv::rectangle(mask, {16, 16}, {111, 111}, cv::Scalar(255), cv::FILLED);
  PainterlyFluidOptions o;
  o.steps = 20;
  const FlowGrid f = painterly_fluid_field(mask, 32, 32, {0, 0, 128, 128}, o);
  // Outside the region: zero; next to its left and right walls: no flow across.
  double across = 0, along = 0;
  for (int j = 6; j < 26; ++j) {
    across += std::abs(f.at(4, j).x) + std::abs(f.at(27, j).x);
    along += std::abs(f.at(4, j).y) + std::abs(f.at(27, j).y);
  }
  EXPECT_EQ(norm(f.at(1, 1)), 0);
  std::printf("next to the walls: |u across| %.3f, |u along| %.3f\n", across, along);
  EXPECT_LT(across, 0.5 * along);
}

TEST(HybridField, TheRbfFieldAtTheBorderTheFluidInside) {
  const Rect r{0, 0, 100, 100};
  FlowGrid t(10, 10, r), v(10, 10, r);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) t.set(i, j, {1, 0}), v.set(i, j, {0, 2});
  cv::Mat dist(100, 100, CV_32F);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) dist.at<float>(y, x) = static_cast<float>(x);  // border at x = 0
  HybridOptions o;
  o.width = 50;
  const FlowGrid h = hybrid_field(t, v, dist, o);
  // The RBF field is scaled to the fluid's mean speed (2).
  EXPECT_NEAR(h.at(0, 5).x, 2 * (50 - 5) / 50.0, 1e-5);  // cell centre at x = 5
  EXPECT_NEAR(h.at(0, 5).y, 2 * 5 / 50.0, 1e-5);
  EXPECT_NEAR(h.at(8, 5).x, 0, 1e-6);  // d = 85 >= w, fluid moving: the fluid
  EXPECT_NEAR(h.at(8, 5).y, 2, 1e-6);
}

TEST(GradientField, StrokesRunAlongEdgesNotAcrossThem) {
  cv::Mat img(200, 200, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(img, {0, 100}, {199, 199}, cv::Scalar(220, 200, 180), cv::FILLED);
  const FlowGrid f = gradient_normal_field(img, 20, 20, {0, 0, 200, 200});
  EXPECT_LE(
      std::min(angle_between_deg(f.at(10, 9), {1, 0}), angle_between_deg(f.at(10, 9), {-1, 0})),
      2.0);
  const FlowGrid c = constant_field(4, 4, {0, 0, 40, 40});
  EXPECT_NEAR(c.at(1, 1).x, std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(c.at(1, 1).y, std::sqrt(0.5), 1e-6);
}

}  // namespace
}  // namespace inkflow
