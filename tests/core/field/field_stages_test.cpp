// The flow-field stages of TVCG 2016 Sec. 4.3–5.3 on planted inputs with
// known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "core/error.h"
#include "core/field/arc_strokes.h"
#include "core/field/circulating_regions.h"
#include "core/field/field_io.h"
#include "core/field/harmonic_whirl.h"
#include "core/field/initial_field.h"
#include "core/field/laplacian_smoothing.h"
#include "core/field/singularities.h"
#include "core/field/tensor_smoothing.h"

namespace inkflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

FlowGrid uniform(int nx, int ny, const Vec2& v) {
  FlowGrid f(nx, ny, {0, 0, nx * 4, ny * 4});
  for (std::size_t c = 0; c < f.size(); ++c)
    f.u[c] = static_cast<float>(v.x), f.v[c] = static_cast<float>(v.y);
  return f;
}

/// Plants a vortex (spin +1: clockwise on screen) of radius r cells at (ci, cj).
void plant_vortex(FlowGrid& f, double ci, double cj, double r) {
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 d{i - ci, j - cj};
      if (norm(d) >= r || norm(d) == 0) continue;
      f.set(i, j, perp(normalized(d)));
    }
}

int count_centres(const FlowGrid& f) {
  int n = 0;
  for (const auto& s : find_singularities(f, false, {}, {0.0, 3.0, 3.0})) n += s.index == 1;
  return n;
}

TEST(PoincareIndex, VortexSaddleAndUniform) {
  FlowGrid f = uniform(32, 32, {1, 0});
  EXPECT_NEAR(poincare_index(f, 10, 10), 0.0, 1e-9);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const Vec2 d{i - 15.5, j - 15.5};
      f.set(i, j, perp(d));  // centre
    }
  EXPECT_NEAR(poincare_index(f, 15, 15), 1.0, 1e-9);
  auto s = find_singularities(f, false, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].kind, SingularityKind::kCentre);
  EXPECT_NEAR(s[0].position.x, 64.0, 4.0);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) f.set(i, j, {i - 15.5, -(j - 15.5)});  // saddle
  EXPECT_NEAR(poincare_index(f, 15, 15), -1.0, 1e-9);
  s = find_singularities(f, false, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].kind, SingularityKind::kSaddle);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) f.set(i, j, {i - 15.5, j - 15.5});  // source
  s = find_singularities(f, false, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].kind, SingularityKind::kNode);
}

TEST(HarmonicField, MeetsItsBoundaryValuesAndIsHarmonicInside) {
  const int nx = 40, ny = 30;
  const double dx = 2.0, dy = 1.5;
  std::vector<unsigned char> fixed(nx * ny, 0);
  std::vector<double> value(nx * ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool edge = i == 0 || j == 0 || i == nx - 1 || j == ny - 1;
      const bool hot = std::hypot(i - 20, j - 15) < 2.0;
      if (edge || hot) {
        fixed[j * nx + i] = 1;
        value[j * nx + i] = hot ? 1.0 : 0.1 * std::sin(0.3 * i);
      }
    }
  const auto w = solve_harmonic(nx, ny, dx, dy, fixed, value);
  double worst_boundary = 0, worst_laplacian = 0, interior_max = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = j * nx + i;
      if (fixed[c]) {
        worst_boundary = std::max(worst_boundary, std::abs(w[c] - value[c]));
        continue;
      }
      const double lap = (w[c - 1] - 2 * w[c] + w[c + 1]) / (dx * dx) +
                         (w[c - nx] - 2 * w[c] + w[c + nx]) / (dy * dy);
      worst_laplacian = std::max(worst_laplacian, std::abs(lap));
      interior_max = std::max(interior_max, w[c]);
    }
  EXPECT_EQ(worst_boundary, 0.0);
  EXPECT_LT(worst_laplacian, 1e-9);
  EXPECT_LT(interior_max, 1.0);  // maximum principle
  EXPECT_GT(interior_max, 0.3);
}

TEST(HarmonicWhirl, SpinsTheWayItIsTold) {
  for (int spin : {1, -1}) {
    FlowGrid f = uniform(64, 64, {1, 0});
    CirculatingRegion reg;
    reg.centre = {128, 128};
    reg.radius = 80;
    reg.spin = spin;
    synthesize_circulating_field(f, {reg}, {});
    // Near the centre the field runs round it: velocity at centre + r e = spin * perp(e).
    int agree = 0, total = 0;
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * kPi * k / 16;
      const Vec2 e{std::cos(a), std::sin(a)};
      const Vec2 v = f.sample(reg.centre + e * 16.0);
      ++total;
      agree += dot(normalized(v), perp(e) * static_cast<double>(spin)) > 0.8;
    }
    EXPECT_EQ(agree, total) << "spin " << spin;
    // Far outside the region the stream is untouched.
    EXPECT_NEAR(f.sample({10, 10}).x, 1.0, 1e-6);
  }
}

TEST(HarmonicWhirl, TheStreamThroughARegionPartsRoundARockAndSlowsInItsLee) {
  // A rock (radius 20 px at (96, 128)) inside a whirl's region (radius 90 px
  // round (160, 128)) in a uniform stream along +x; the whirl's own speed 0,
  // so what is left is the stream interpolated through the region.
  const Vec2 rock{96, 128};
  auto run = [&](bool project) {
    FlowGrid f = uniform(64, 64, {1, 0});
    std::vector<unsigned char> solid(f.size(), 0);
    for (int j = 0; j < f.ny; ++j)
      for (int i = 0; i < f.nx; ++i)
        if (distance(f.cell_centre(i, j), rock) < 20) {
          solid[f.index(i, j)] = 1;
          f.u[f.index(i, j)] = f.v[f.index(i, j)] = 0;
        }
    CirculatingRegion reg;
    reg.centre = {160, 128};
    reg.radius = 90;
    WhirlOptions o;
    o.speed = 0;
    o.far_reach = 0;
    o.project_stream = project;
    synthesize_circulating_field(f, {reg}, solid, o);
    return f;
  };
  const FlowGrid plain = run(false), projected = run(true);
  // Just behind the rock the water slows (potential flow round a cylinder:
  // u = 1 - R^2 / d^2 = 0.56 at d = 30 px); interpolated, it runs on at ~1.
  const Vec2 lee = rock + Vec2(30, 0);
  EXPECT_GT(plain.sample(lee).x, 0.9);
  EXPECT_LT(projected.sample(lee).x, 0.75);
  EXPECT_GT(projected.sample(lee).x, 0.2);
  // Beside the rock it speeds up (u = 1 + R^2 / d^2 at d = 30 px across).
  EXPECT_GT(projected.sample(rock + Vec2(0, 30)).x, 1.2);
  // Outside the region nothing changed.
  EXPECT_NEAR(projected.sample({10, 10}).x, 1.0, 1e-6);
  EXPECT_NEAR(projected.sample({250, 30}).x, 1.0, 1e-6);
}

TEST(TensorSmoothing, RemovesAPlantedConcentricSingularity) {
  FlowGrid f = uniform(64, 64, {1, 0.2});
  plant_vortex(f, 30.5, 30.5, 6.0);
  ASSERT_GE(count_centres(f), 1);
  tensor_smooth(f, {1, 0.2}, {});
  EXPECT_EQ(count_centres(f), 0);
  // Every cell now runs with the global direction (within 90 degrees).
  for (std::size_t c = 0; c < f.size(); ++c) EXPECT_GT(f.u[c] + 0.2f * f.v[c], 0.f);
}

TEST(TensorSmoothing, LeavesSkippedCellsAlone) {
  FlowGrid f = uniform(32, 32, {1, 0});
  plant_vortex(f, 15.5, 15.5, 5.0);
  const FlowGrid before = f;
  std::vector<unsigned char> skip(f.size(), 0);
  for (int j = 8; j < 24; ++j)
    for (int i = 8; i < 24; ++i) skip[f.index(i, j)] = 1;
  tensor_smooth(f, {1, 0}, skip);
  for (int j = 8; j < 24; ++j)
    for (int i = 8; i < 24; ++i) EXPECT_EQ(f.u[f.index(i, j)], before.u[f.index(i, j)]);
}

TEST(LaplacianSmoothing, RemovesAPlantedCrease) {
  FlowGrid f = uniform(48, 48, {1, 0});
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 48; ++i) {
      const double a = (j < 24 ? 50.0 : -50.0) * kPi / 180.0;  // 100 degrees across row 24
      f.set(i, j, {std::cos(a), std::sin(a)});
    }
  const auto before = find_creases(f, {});
  int n_before = 0;
  for (auto c : before) n_before += c;
  ASSERT_GT(n_before, 40);
  const auto rep = laplacian_smooth_creases(f, {}, {});
  EXPECT_EQ(rep.crease_cells, n_before);
  EXPECT_GT(rep.solved_cells, rep.crease_cells);
  const auto after = find_creases(f, {});
  int n_after = 0;
  for (auto c : after) n_after += c;
  EXPECT_EQ(n_after, 0);
  // Far from the crease nothing moved.
  EXPECT_NEAR(std::atan2(f.v[f.index(10, 2)], f.u[f.index(10, 2)]) * 180 / kPi, 50.0, 1e-4);
}

SkeletalStroke line_stroke(int id, const Vec2& a, const Vec2& b) {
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

TEST(InitialField, FollowsTheStrokesOrientedByTheGlobalDirection) {
  std::vector<SkeletalStroke> strokes;
  // Strokes drawn right-to-left and left-to-right at 20 degrees below the x axis.
  const Vec2 d{std::cos(0.35), std::sin(0.35)};
  for (int k = 0; k < 6; ++k) {
    const Vec2 a{40.0, 30.0 + 30 * k};
    strokes.push_back(k % 2 ? line_stroke(k, a, a + d * 150) : line_stroke(k, a + d * 150, a));
  }
  const Rect region{0, 0, 256, 256};
  const InitialField f =
      build_initial_field(strokes, 64, 64, region, {}, {1, 0}, StrokeRelation::kParallel);
  int checked = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      EXPECT_LT(angle_between_deg(f.field.at(i, j), d), 3.0) << i << "," << j;
      checked += f.known[f.field.index(i, j)];
    }
  EXPECT_GT(checked, 200);
  // Perpendicular relation: the flow crosses the strokes, on the side of V_global = (0, 1).
  const InitialField g =
      build_initial_field(strokes, 64, 64, region, {}, {0, 1}, StrokeRelation::kPerpendicular);
  EXPECT_LT(angle_between_deg(g.field.at(32, 32), perp(d) * (perp(d).y > 0 ? 1.0 : -1.0)), 3.0);
}

// Open water far from the few strokes a lake holds moves at S_field, the
// field's mean speed. Propagated as it is, its strength was that of the
// strokes' fringe cells, clamped at min_strength (Wang Ximeng's lake with
// four strokes found ran at 0.29 S_field, with none at 1.00).
TEST(InitialField, OpenWaterFarFromTheStrokesMovesAtTheFieldsMeanSpeed) {
  const std::vector<SkeletalStroke> strokes = {line_stroke(0, {100, 120}, {160, 120}),
                                               line_stroke(1, {100, 130}, {160, 130})};
  const Rect region{0, 0, 512, 256};
  auto open_speed = [&](bool fill_at_s_field) {
    InitialFieldOptions o;
    o.strength_scale = 1.5;
    o.fill_at_s_field = fill_at_s_field;
    const InitialField f =
        build_initial_field(strokes, 128, 64, region, {}, {1, 0}, StrokeRelation::kParallel, o);
    std::vector<double> far;  // cells over 24 cells (96 px) from the strokes' cells
    for (int j = 0; j < f.field.ny; ++j)
      for (int i = 0; i < f.field.nx; ++i)
        if (std::hypot(std::max(0, std::abs(i - 32) - 8), j - 31) > 24)
          far.push_back(norm(f.field.at(i, j)));
    EXPECT_GT(far.size(), 4000u);
    std::nth_element(far.begin(), far.begin() + far.size() / 2, far.end());
    const double median = far[far.size() / 2];
    std::printf("fill_at_s_field %d: open water's median speed %.3f px/frame (S_field 1.5)\n",
                fill_at_s_field, median);
    return median;
  };
  EXPECT_NEAR(open_speed(true), 1.5, 0.1);
  EXPECT_LT(open_speed(false), 1.0);  // the fringe's strength
}

/// A stroke whose skeleton is an arc of radius r round c from angle a0 over span radians.
SkeletalStroke arc_stroke(int id, const Vec2& c, double r, double a0, double span) {
  SkeletalStroke s;
  s.id = id;
  for (int t = 0; t <= 40; ++t) {
    const double a = a0 + span * t / 40;
    s.skeleton.push_back(c + Vec2(std::cos(a), std::sin(a)) * r);
  }
  return s;
}

TEST(ArcStrokes, FindsAWhirlsArcsButNotStraightStrokes) {
  std::vector<SkeletalStroke> strokes;
  const Vec2 c{200, 150};
  for (int k = 0; k < 3; ++k) strokes.push_back(arc_stroke(k, c, 20 + 12 * k, k * 2.0, 2.2));
  strokes.push_back(line_stroke(9, {20, 20}, {180, 30}));
  strokes.back().skeleton = {{20, 20}, {60, 22}, {100, 25}, {140, 27}, {180, 30}, {200, 31}};
  const auto arcs = find_arc_strokes(strokes, {0, 0, 400, 300});
  ASSERT_EQ(arcs.size(), 3u);
  FlowGrid stream = uniform(100, 75, {1, 0});
  const auto regions = regions_from_arcs(arcs, {}, stream, {}, {Vec2(150, 170)}, {1, 0});
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_LT(distance(regions[0].centre, c), 2.0);
  // The whirl sits downstream of the rock at (150, 170) and above its wake axis
  // (smaller y), so its stream side is the top: the top must move with the
  // stream (+x). Velocity at centre + r e is spin * perp(e); e = (0, -1):
  // perp(e) = (1, 0), so spin = +1.
  EXPECT_EQ(regions[0].spin, 1);
}

TEST(ArcStrokes, AHookOrATightCurlIsNoWhirl) {
  // A grass blade's hooked tip (radius 5 px, 210 deg, as on Wang Ximeng's
  // marsh) made a whirl on its own (one arc of >= 150 deg does); and an arc
  // of radius 10 drawn with a 6-px brush is a curl, not a ring round an eye.
  std::vector<SkeletalStroke> strokes;
  strokes.push_back(arc_stroke(0, {100, 100}, 5, 0.0, 3.7));
  strokes.back().mean_width = 4.7;
  strokes.push_back(arc_stroke(1, {300, 100}, 10, 0.0, 3.7));
  strokes.back().mean_width = 6;
  strokes.push_back(arc_stroke(2, {200, 220}, 20, 0.0, 3.7));  // a ring
  strokes.back().mean_width = 6;
  const auto arcs = find_arc_strokes(strokes, {0, 0, 400, 300});
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].stroke, 2);
  ArcOptions any;
  any.min_radius = any.min_radius_widths = 0;
  EXPECT_EQ(find_arc_strokes(strokes, {0, 0, 400, 300}, any).size(), 3u);
}

TEST(ArcStrokes, ALoneCurlOrArcsRoundDifferentCentresAreNoWhirl) {
  // "Enough arc strokes": one arc, however far it turns, is a curl (it made
  // a whirl alone when it turned 150 deg); and arcs centred a third of a
  // radius apart or more are a marsh's curved bank lines, not rings round
  // one eye.
  FlowGrid stream = uniform(100, 75, {1, 0});
  auto regions = [&](const std::vector<SkeletalStroke>& strokes) {
    return regions_from_arcs(find_arc_strokes(strokes, {0, 0, 400, 300}), {}, stream, {}, {},
                             {1, 0});
  };
  EXPECT_TRUE(regions({arc_stroke(0, {200, 150}, 30, 0.0, 4.0)}).empty());
  EXPECT_TRUE(
      regions({arc_stroke(0, {200, 150}, 30, 0.0, 2.6), arc_stroke(1, {215, 150}, 40, 3.0, 2.6)})
          .empty());
  // (The marsh's bank lines that joined lay 0.33 r apart; 0.35 r here.)
  EXPECT_TRUE(
      regions({arc_stroke(0, {200, 150}, 30, 0.0, 2.6), arc_stroke(1, {210.5, 150}, 40, 3.0, 2.6)})
          .empty());
  // The same two rings round one eye are a whirl.
  EXPECT_EQ(
      regions({arc_stroke(0, {200, 150}, 30, 0.0, 2.6), arc_stroke(1, {202, 150}, 40, 3.0, 2.6)})
          .size(),
      1u);
}

TEST(ArcStrokes, TwoHalvesOfOneRingAreNoWhirl) {
  // A cap drawn in two strokes (a distant peak's caret on Lan Ying's sky,
  // scanned as a JPEG at quality 70): two arcs round one centre, radii 12.6
  // and 11.5 px, 6.0 and 2.7 px wide, 83 and 109 deg on either side of its
  // top. They made a whirl of two "rings" that streamed the caret as water.
  // One ring drawn in two pieces is one ring; a second ring outside the first
  // (radius 20) makes the whirl.
  FlowGrid stream = uniform(100, 75, {1, 0});
  const double top = -std::numbers::pi / 2;
  auto cap = [&](double r_right) {
    std::vector<SkeletalStroke> strokes{arc_stroke(0, {200, 150}, 12.6, top - 1.45, 1.45),
                                        arc_stroke(1, {200, 150}, r_right, top + 0.05, 1.9)};
    strokes[0].mean_width = 6.0;
    strokes[1].mean_width = 2.7;
    const auto arcs = find_arc_strokes(strokes, {0, 0, 400, 300});
    EXPECT_EQ(arcs.size(), 2u) << r_right;
    return regions_from_arcs(arcs, {}, stream, {}, {}, {1, 0});
  };
  EXPECT_TRUE(cap(11.5).empty());
  EXPECT_EQ(cap(20).size(), 1u);
}

TEST(ArcStrokes, AWiderBendRoundAWhirlDoesNotWidenIt) {
  // A whirl of three rings round (200, 150), radius at most 44, and two
  // stream strokes bending at radius ~100 round a centre 117 px away, outside
  // the whirl's region (2 x 44 px), whose disc (2 x 100 px) would take the
  // whirl in. It was merged into the whirl and widened it to 200 px; the
  // whirl must keep its rings' extent and strokes.
  std::vector<SkeletalStroke> strokes;
  const Vec2 c{200, 150};
  for (int k = 0; k < 3; ++k) strokes.push_back(arc_stroke(k, c, 20 + 12 * k, k * 2.0, 2.2));
  const Vec2 far{100, 90};
  strokes.push_back(arc_stroke(5, far, 97, 0.1, 1.8));
  strokes.push_back(arc_stroke(6, far + Vec2(6, 4), 100, 0.2, 1.7));
  const auto arcs = find_arc_strokes(strokes, {0, 0, 600, 400});
  ASSERT_EQ(arcs.size(), 5u);
  FlowGrid stream = uniform(150, 100, {1, 0});
  const auto regions = regions_from_arcs(arcs, {}, stream, {}, {Vec2(150, 170)}, {1, 0});
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_LT(distance(regions[0].centre, c), 2.0);
  EXPECT_NEAR(regions[0].radius, 2 * 44.0, 1.0);
  EXPECT_EQ(regions[0].strokes.size(), 3u);
}

TEST(FieldIo, ExrRoundTripKeepsValuesRegionAndParams) {
  FlowGrid f(5, 3, {10, 20, 50, 30});
  for (std::size_t c = 0; c < f.size(); ++c) f.u[c] = 0.25f * c, f.v[c] = -1.5f + c;
  const std::string path =
      (std::filesystem::temp_directory_path() / "inkflow_field_test.exr").string();
  write_field_exr(path, f, {{"answer", 42}});
  const FieldFile back = read_field_exr(path);
  EXPECT_EQ(back.field.nx, 5);
  EXPECT_EQ(back.field.ny, 3);
  EXPECT_EQ(back.field.region, f.region);
  EXPECT_EQ(back.field.u, f.u);
  EXPECT_EQ(back.field.v, f.v);
  EXPECT_EQ(back.params.at("answer"), 42);
  std::filesystem::remove(path);
  EXPECT_THROW(read_field_exr(path), InputError);
}

// Issue 18: a field whose cells hold NaN or an absurd speed is refused (the
// trackers would step strokes off the grid), naming the file and the cell.
TEST(FieldIo, ANonFiniteOrHugeVelocityIsRefused) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "inkflow_field_nan.exr").string();
  for (float bad : {std::nanf(""), 1e30f}) {
    FlowGrid f(4, 4, {0, 0, 40, 40});
    f.u[6] = bad;
    write_field_exr(path, f, {});
    try {
      read_field_exr(path);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cell (2, 1)"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

/// An axial field (cos 2a, sin 2a) turning round (cx, cy) painting pixels.
FlowGrid axial_vortex(int n, double cx, double cy) {
  FlowGrid f(n, n, {0, 0, n * 4, n * 4});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 r = f.cell_centre(i, j) - Vec2(cx, cy);
      const double a = std::atan2(r.x, -r.y);  // tangential direction's angle
      f.set(i, j, {std::cos(2 * a), std::sin(2 * a)});
    }
  return f;
}

TEST(CirculatingRegions, NoWhirlInCalmWaterWithoutPaintedArcs) {
  // A centre of the interpolated field with only straight strokes passing
  // round it (calm water between ripple lines): no whirl.
  const Vec2 c{128, 128};
  const FlowGrid axial = axial_vortex(64, c.x, c.y);
  const FlowGrid stream = uniform(64, 64, {1, 0});
  Singularity s;
  s.position = c;
  std::vector<SkeletalStroke> straight;
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2;
    const Vec2 e{std::cos(a), std::sin(a)}, t = perp(e);
    straight.push_back(line_stroke(k, c + e * 30 - t * 25, c + e * 30 + t * 25));
  }
  EXPECT_TRUE(find_circulating_regions({s}, axial, stream, straight, {}, {1, 0}).empty());
  // Without the painted-arc rules (any one stroke running round it) they made one.
  CirculationOptions lax;
  lax.min_turn_deg = 0;
  lax.min_strokes = 1;
  lax.min_radius = 0;
  EXPECT_EQ(find_circulating_regions({s}, axial, stream, straight, {}, {1, 0}, lax).size(), 1u);
  // The same centre with painted arcs round it: a whirl.
  std::vector<SkeletalStroke> arcs;
  for (int k = 0; k < 3; ++k) {
    SkeletalStroke st = arc_stroke(k, c, 24 + 10 * k, k * 2.0, 2.0);
    st.flow_path = fit_uniform_bspline(st.skeleton, 5);
    arcs.push_back(st);
  }
  const auto regions = find_circulating_regions({s}, axial, stream, arcs, {}, {1, 0});
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].strokes.size(), 3u);
  // A lone small arc is not enough either (a region needs two arc strokes).
  EXPECT_TRUE(find_circulating_regions({s}, axial, stream, {arcs[0]}, {}, {1, 0}).empty());
}

}  // namespace
}  // namespace inkflow
