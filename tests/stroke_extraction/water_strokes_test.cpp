// Water-stroke identification (issue 11, Sec. 4.2): synthetic paintings are
// all water; a hand-made scene separates ripple lines from foliage dots,
// reeds and a lone sandbar; the labelled real set is scored at ink level.
#include "stroke_extraction/water_strokes.h"

#include <gtest/gtest.h>

#include <tuple>

#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "core/animation/background.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/ink_density.h"
#include "stroke_extraction/ink_segmentation.h"
#include "tests/real/real_set.h"

namespace inkflow {
namespace {

/// Fraction of the extracted strokes' skeleton length flagged water.
double water_length_fraction(const StrokeSet& set) {
  double all = 0, water = 0;
  for (const auto& s : set.strokes) {
    all += s.length;
    if (s.water) water += s.length;
  }
  return all > 0 ? water / all : 0;
}

class SyntheticWater : public testing::TestWithParam<std::pair<int, bool>> {};

TEST_P(SyntheticWater, NearlyEveryStrokeOfASyntheticPaintingIsWater) {
  const auto [seed, aged] = GetParam();
  const SynthOptions o = aged ? SynthOptions::dense_aged(seed) : [&] {
    SynthOptions c;
    c.seed = seed;
    return c;
  }();
  const SynthPainting p = generate_synthetic_painting(o);
  StrokeSet set = extract_strokes(p.image, {}, {});
  const cv::Mat region(p.image.size(), CV_8U, cv::Scalar(255));
  const WaterIdentification id =
      identify_water_strokes(p.image, region, set, p.truth.flow.direction, false);
  const double f = water_length_fraction(set);
  for (std::size_t k = 0; k < set.strokes.size(); ++k)
    if (!set.strokes[k].water)
      std::printf(
          "  still: %.0f px at (%.0f, %.0f): %s (family %.2f, sides %.2f, clutter %.3f, in water "
          "%.2f)\n",
          set.strokes[k].length, set.strokes[k].skeleton.front().x,
          set.strokes[k].skeleton.front().y, id.features[k].reason.c_str(), id.features[k].family,
          id.features[k].sides, id.features[k].clutter, id.features[k].in_water);
  std::printf("seed %d%s: %d of %zu strokes water, %.3f of their length\n", seed,
              aged ? " (dense + aged)" : "", id.water_strokes, set.strokes.size(), f);
  // Clean synthetic paintings place lone strokes hugging rocks and the bank,
  // which the real set teaches to read as shore lines: part of them stay still.
  EXPECT_GE(f, aged ? 0.85 : 0.55);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SyntheticWater,
                         testing::Values(std::pair{41, false}, std::pair{42, false},
                                         std::pair{72, true}, std::pair{73, true}));

/// Uniform draws from the engine's own bits (the same on every standard library).
struct Rng {
  std::mt19937 engine;
  explicit Rng(unsigned seed) : engine(seed) {}
  double uniform(double a, double b) { return a + (b - a) * (engine() / 4294967296.0); }
};

/// A hand-made scene on paper: a lake of ten near-parallel ripple lines, a
/// tree of foliage dots above it, a clump of reeds across the flow at its
/// right and one lone long sandbar line far below.
struct HandMade {
  cv::Mat image;
  cv::Rect lake, tree, reeds, sandbar;
};

HandMade hand_made() {
  HandMade h;
  h.image = cv::Mat(520, 720, CV_8UC3, cv::Scalar(205, 222, 232));
  Rng rng(7);
  cv::Mat img = h.image;
  h.lake = {60, 200, 420, 150};
  for (int k = 0; k < 10; ++k) {  // ripples: gently waving lines along the flow
    std::vector<cv::Point> pts;
    const int y = 210 + 14 * k;
    const int x0 = 70 + static_cast<int>(rng.uniform(0, 40)),
              x1 = 460 - static_cast<int>(rng.uniform(0, 40));
    for (int x = x0; x <= x1; x += 4)
      pts.emplace_back(x, y + static_cast<int>(std::lround(2.0 * std::sin(x * 0.05 + k))));
    cv::polylines(img, pts, false, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  }
  h.tree = {100, 40, 260, 120};
  for (int k = 0; k < 160; ++k) {  // foliage: short dabs in every direction
    const cv::Point c(h.tree.x + static_cast<int>(rng.uniform(0, h.tree.width)),
                      h.tree.y + static_cast<int>(rng.uniform(0, h.tree.height)));
    const double a = rng.uniform(0, M_PI);
    const cv::Point d(static_cast<int>(6 * std::cos(a)), static_cast<int>(6 * std::sin(a)));
    cv::line(img, c - d, c + d, cv::Scalar(50, 60, 60), 3, cv::LINE_AA);
  }
  h.reeds = {520, 180, 120, 200};
  for (int k = 0; k < 14; ++k) {  // reeds: long strokes across the flow
    const int x = h.reeds.x + 8 * k;
    cv::line(img, {x, h.reeds.y + 190}, {x + 6, h.reeds.y + 10}, cv::Scalar(60, 70, 70), 2,
             cv::LINE_AA);
  }
  h.sandbar = {200, 460, 300, 12};  // one lone long line
  cv::line(img, {200, 466}, {500, 466}, cv::Scalar(90, 100, 110), 4, cv::LINE_AA);
  return h;
}

/// Length of the lake's strokes and of the others (foliage, reeds, sandbar),
/// all and those that are water, pixels.
struct LakeWater {
  double lake_all = 0, lake_water = 0, other_all = 0, other_water = 0;
  double lake() const { return lake_water / lake_all; }
  double other() const { return other_water / other_all; }
};
LakeWater water_lengths(const HandMade& h, const StrokeSet& set) {
  LakeWater w;
  for (const auto& s : set.strokes) {
    Vec2 c;
    for (const Vec2& v : s.skeleton) c += v;
    c = c / static_cast<double>(s.skeleton.size());
    const bool in_lake = h.lake.contains(cv::Point(cvRound(c.x), cvRound(c.y)));
    (in_lake ? w.lake_all : w.other_all) += s.length;
    if (s.water) (in_lake ? w.lake_water : w.other_water) += s.length;
  }
  return w;
}

TEST(WaterStrokes, RipplesMoveWhileFoliageReedsAndALoneSandbarStay) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(h.image, {}, {});
  identify_water_strokes(h.image, region, set, {1, 0}, false);
  const LakeWater w = water_lengths(h, set);
  std::printf("lake: %.0f of %.0f px water; foliage, reeds, sandbar: %.0f of %.0f px water\n",
              w.lake_water, w.lake_all, w.other_water, w.other_all);
  ASSERT_GT(w.lake_all, 2000);
  ASSERT_GT(w.other_all, 500);
  EXPECT_GE(w.lake(), 0.9);
  EXPECT_LE(w.other(), 0.05);
}

// is_shape_mark (what the texture takes as a net's marks) is the
// identification's first three tests: every stroke they refuse is a shape
// mark, and no stroke that passed them (water, or refused later) is one.
TEST(WaterStrokes, ShapeMarksAreWhatTheFirstThreeTestsRefuse) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(h.image, {}, {});
  const WaterStrokeOptions o;
  const WaterIdentification id = identify_water_strokes(h.image, region, set, {1, 0}, false, o);
  int marks = 0, others = 0;
  for (std::size_t k = 0; k < set.strokes.size(); ++k) {
    const std::string& why = id.features[k].reason;
    if (why.rfind("out of the water", 0) == 0 || why.find("whirl") != std::string::npos) continue;
    const bool shape = why == "short" || why == "not elongated" || why == "curled";
    EXPECT_EQ(is_shape_mark(set.strokes[k], o), shape) << k << " " << why;
    (shape ? marks : others) += 1;
  }
  std::printf("%d shape marks, %d others\n", marks, others);
  EXPECT_GT(marks, 10);  // the foliage's dots
  EXPECT_GT(others, 10);
}

// A user types the flow's direction roughly. Within aligned_deg of it the
// painted lines give its orientation (issue 11: on Lan Ying's lake a
// direction 17 degrees off lost half the water's ink: the water mask's and
// the tests' "along the flow" took the typed direction as exact).
TEST(WaterStrokes, ADirectionTypedRoughlyTakesThePaintedLinesOrientation) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  const StrokeSet extracted = extract_strokes(h.image, {}, {});
  for (const double deg : {-25.0, 15.0, 25.0}) {
    const Vec2 typed(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
    StrokeSet set = extracted;
    const WaterIdentification id = identify_water_strokes(h.image, region, set, typed, false);
    const LakeWater w = water_lengths(h, set);
    const double lake = w.lake(), other = w.other();
    std::printf("typed %+.0f deg: used %.1f deg; lake %.2f water, others %.2f\n", deg,
                std::atan2(id.direction.y, id.direction.x) * 180 / M_PI, lake, other);
    EXPECT_NEAR(std::atan2(id.direction.y, id.direction.x), 0.0, 2.0 * M_PI / 180) << deg;
    EXPECT_GE(lake, 0.9) << deg;
    EXPECT_LE(other, 0.05) << deg;
    WaterStrokeOptions as_typed;
    as_typed.min_direction_correction = 90;
    StrokeSet raw = extracted;
    identify_water_strokes(h.image, region, raw, typed, false, as_typed);
    const double lake_as_typed = water_lengths(h, raw).lake();
    std::printf("  as typed: lake %.2f water\n", lake_as_typed);
    if (std::abs(deg) >= 25) {
      EXPECT_LT(lake_as_typed, 0.5) << deg;  // what it fixes
    }
  }
}

// Typed beyond reach of the painted lines (45 and 90 degrees off), nothing is
// told water along them, but the identification still names the orientation
// most lines run along (what init and extract then suggest), and water told
// along it is the lake's.
TEST(WaterStrokes, ADirectionBeyondReachStillNamesThePaintedLines) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  const StrokeSet extracted = extract_strokes(h.image, {}, {});
  for (const double deg : {45.0, 90.0, -60.0}) {
    const Vec2 typed(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180));
    StrokeSet set = extracted;
    const WaterIdentification id = identify_water_strokes(h.image, region, set, typed, false);
    const double lines = std::atan2(id.lines.y, id.lines.x) * 180 / M_PI;
    std::printf("typed %+.0f deg: %d water strokes; the lines run at %.1f deg\n", deg,
                id.water_strokes, lines);
    EXPECT_LT(water_lengths(h, set).lake(), 0.5) << deg;
    EXPECT_NEAR(lines, 0.0, 2.0) << deg;
    StrokeSet again = extracted;
    identify_water_strokes(h.image, region, again, id.lines, false);
    EXPECT_GE(water_lengths(h, again).lake(), 0.9) << deg;
  }
}

/// Skeleton length of the strokes whose mean point lies inside a box and of
/// the rest, and how much of each is water; prints each stroke inside.
struct InsideOutside {
  double in = 0, in_water = 0, out = 0, out_water = 0;
  double in_share() const { return in > 0 ? in_water / in : 0; }
  double out_share() const { return out > 0 ? out_water / out : 0; }
};

InsideOutside water_inside(const StrokeSet& set, const WaterIdentification& id, const cv::Rect& box,
                           const char* what) {
  InsideOutside r;
  for (std::size_t k = 0; k < set.strokes.size(); ++k) {
    const SkeletalStroke& s = set.strokes[k];
    Vec2 c;
    for (const Vec2& v : s.skeleton) c += v;
    c = c / static_cast<double>(s.skeleton.size());
    const bool inside = box.contains(cv::Point(cvRound(c.x), cvRound(c.y)));
    (inside ? r.in : r.out) += s.length;
    if (s.water) (inside ? r.in_water : r.out_water) += s.length;
    if (inside)
      std::printf("  %s at %.0f,%.0f: side contrast %.1f, family %.2f, sides %.2f -> %s\n", what,
                  c.x, c.y, id.features[k].side_contrast, id.features[k].family,
                  id.features[k].sides, s.water ? "water" : id.features[k].reason.c_str());
  }
  return r;
}

/// A lake of near-parallel ripple lines with a spit lying in it along the
/// flow: a band of pale green sand (its chromaticity within the water mask's
/// colour threshold, 15 delta E from the paper) outlined above and below by
/// lines as long, straight and parallel as the ripples.
struct Spit {
  cv::Mat image;
  cv::Rect sand;
};

Spit spit_in_a_lake() {
  Spit h;
  h.image = cv::Mat(420, 720, CV_8UC3, cv::Scalar(205, 222, 232));
  h.sand = {220, 196, 300, 22};
  h.image(h.sand).setTo(cv::Scalar(196, 236, 222));
  for (int y : {h.sand.y, h.sand.y + h.sand.height})
    cv::line(h.image, {h.sand.x + 4, y}, {h.sand.x + h.sand.width - 4, y}, cv::Scalar(80, 90, 100),
             3, cv::LINE_AA);
  for (int k = 0; k < 14; ++k) {  // ripples above and below, 14 px apart
    const int y = 80 + 14 * k + (k >= 7 ? 70 : 0);
    std::vector<cv::Point> pts;
    for (int x = 90; x <= 640; x += 4)
      pts.emplace_back(x, y + static_cast<int>(std::lround(2.0 * std::sin(x * 0.05 + k))));
    cv::polylines(h.image, pts, false, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  }
  return h;
}

TEST(WaterStrokes, TheOutlinesOfASpitStayWhileTheRipplesRoundItMove) {
  const Spit h = spit_in_a_lake();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  cv::Rect outlines = h.sand;
  outlines.y -= 6, outlines.height += 12;
  auto score = [&](double max_side_contrast) {
    StrokeSet set = extract_strokes(h.image, {}, {});
    WaterStrokeOptions o;
    o.max_side_contrast = max_side_contrast;
    const WaterIdentification id = identify_water_strokes(h.image, region, set, {1, 0}, false, o);
    const InsideOutside w = water_inside(set, id, outlines, "spit outline");
    std::printf(
        "max_side_contrast %.0f: ripples %.0f of %.0f px water, spit outlines %.0f of %.0f\n",
        max_side_contrast, w.out_water, w.out, w.in_water, w.in);
    EXPECT_GT(w.out, 5000);
    EXPECT_GT(w.in, 400);
    return std::pair{w.out_share(), w.in_share()};
  };
  const auto [ripples, spit] = score(WaterStrokeOptions{}.max_side_contrast);
  EXPECT_GE(ripples, 0.9);
  EXPECT_LE(spit, 0.05);
  // Without the side-contrast rule the outlines pass every other one.
  const auto [ripples_off, spit_off] = score(0);
  EXPECT_GE(spit_off, 0.9);
  EXPECT_GE(ripples_off, 0.9);
}

/// Paper with a whirl painted in open water: four concentric ring arcs round
/// a paper eye.
cv::Mat painted_whirl(cv::Point centre, int rings = 4) {
  cv::Mat image(440, 460, CV_8UC3, cv::Scalar(205, 222, 232));
  for (int k = 0; k < rings; ++k) {
    std::vector<cv::Point> pts;
    const double r = 22 + 12 * k;
    for (double a = 40.0 * k; a <= 40.0 * k + 200; a += 4)
      pts.emplace_back(centre.x + static_cast<int>(std::lround(r * std::cos(a * M_PI / 180))),
                       centre.y + static_cast<int>(std::lround(r * std::sin(a * M_PI / 180))));
    cv::polylines(image, pts, false, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  }
  return image;
}

/// Length of the water strokes and of all strokes (px) identified in image
/// with the whole image as the region, or the given rectangle.
std::pair<double, double> water_and_all(
    const cv::Mat& image, double max_eye_ink, const std::optional<Rect>& rect = std::nullopt,
    int blank_min_rings = WaterStrokeOptions().blank_min_rings) {
  FlowRegions regions;
  if (rect) regions.rects.push_back(*rect);
  StrokeSet set = extract_strokes(image, regions, {});
  const cv::Mat region = rect ? region_mask(regions, image.cols, image.rows)
                              : cv::Mat(image.size(), CV_8U, cv::Scalar(255));
  WaterStrokeOptions o;
  o.max_eye_ink = max_eye_ink;
  o.blank_min_rings = blank_min_rings;
  if (max_eye_ink >= 1) o.blank_min_family = o.blank_min_rings = 0;  // every check off
  identify_water_strokes(image, region, set, {1, 0}, false, o);
  double water = 0, all = 0;
  for (const auto& s : set.strokes) {
    all += s.length;
    if (s.water) water += s.length;
  }
  return {water, all};
}

TEST(WaterStrokes, AWhirlsRingsRoundAPaperEyeMove) {
  const auto [water, all] =
      water_and_all(painted_whirl({220, 220}), WaterStrokeOptions{}.max_eye_ink);
  std::printf("whirl rings: %.0f of %.0f px water\n", water, all);
  EXPECT_GT(all, 500);
  EXPECT_GE(water, 0.9 * all);
}

// On water left blank a whirl needs blank_min_rings rings, out in the water
// too: on Wang Ximeng's bridge crop scanned at 1.25 times, two arcs of a
// shore's outline were a whirl of two rings, apart from the land by the
// width of the outline, and moved 1094 units.
TEST(WaterStrokes, TwoRingsOnBlankWaterAreNoWhirl) {
  const double eye = WaterStrokeOptions{}.max_eye_ink;
  const auto [water, all] = water_and_all(painted_whirl({220, 220}, 2), eye);
  const auto [water2, all2] = water_and_all(painted_whirl({220, 220}, 2), eye, std::nullopt, 2);
  std::printf("two rings on blank paper: %.0f of %.0f px water (%.0f with blank_min_rings 2)\n",
              water, all, water2);
  EXPECT_GT(all, 200);
  EXPECT_EQ(water, 0);
  EXPECT_GE(water2, 0.9 * all2);
}

TEST(WaterStrokes, ARocksCurledEndIsNoWhirlOnABlankRiver) {
  // Lan Ying's river left as bare silk (the labelled set): the curled
  // outlines of two rocks' ends, with the rocks' texture inside them, were
  // taken for whirls' rings and moved. The eye and blank checks kept them
  // still; since a whirl's rings must lie at radii apart by half their
  // widths' sum (ArcOptions::min_arcs) the curl is one ring (its two arcs:
  // radii 20.4 and 16.9 px, 7.1 and 7.5 px wide) and no whirl even with
  // those checks off (the eye check: AWhirlWithInkInItsEyeStaysStill).
  const test::RealPainting r = test::load_real_painting("lanying_river");
  const Rect rect{0, 60, 1300, 420};  // the rectangle first tried by hand
  const auto [water, all] = water_and_all(r.painting, WaterStrokeOptions{}.max_eye_ink, rect);
  const auto [water_off, all_off] = water_and_all(r.painting, 1.0, rect);
  std::printf("blank river: %.0f of %.0f px water (%.0f without the eye and blank checks)\n", water,
              all, water_off);
  EXPECT_GT(all, 1000);
  EXPECT_EQ(water, 0);
  EXPECT_EQ(water_off, 0);
}

// A whirl's rings round an eye holding ink (a rock's texture strokes inside
// its curled outline) stay still (WaterStrokeOptions::max_eye_ink); with the
// check off the same rings are water.
TEST(WaterStrokes, AWhirlWithInkInItsEyeStaysStill) {
  const cv::Point c{220, 220};
  cv::Mat image = painted_whirl(c);
  for (int k = -1; k <= 1; ++k)  // three short texture strokes, 2 px wide, in a 15-px eye
    cv::line(image, c + cv::Point(-7, 5 * k - 3), c + cv::Point(7, 5 * k + 2),
             cv::Scalar(80, 90, 100), 2, cv::LINE_AA);
  const auto [water, all] = water_and_all(image, WaterStrokeOptions{}.max_eye_ink);
  const auto [water_off, all_off] = water_and_all(image, 1.0);
  std::printf("whirl with ink in its eye: %.0f of %.0f px water (%.0f without the eye check)\n",
              water, all, water_off);
  EXPECT_GT(all, 500);
  EXPECT_LT(water, 0.1 * all);
  EXPECT_GE(water_off, 0.7 * all_off);
}

// Only the water moves: ripple lines that run on out of the water (here the
// user's water ends at x = 380, the lines at x = 420-460) are cut where they
// leave it; the cut-off ends stay still, and no ink is lost.
TEST(WaterStrokes, ALineRunningOutOfTheWaterIsCutWhereItLeaves) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  const StrokeSet extracted = extract_strokes(h.image, {}, {});
  cv::Mat drawn = cv::Mat::zeros(h.image.size(), CV_8U);
  drawn(cv::Rect(0, 0, 380, 520)).setTo(255);
  auto lake_length = [&](const StrokeSet& set, bool water) {
    double len = 0;
    for (const auto& s : set.strokes)
      if (s.water == water &&
          h.lake.contains(cv::Point(cvRound(s.skeleton[0].x), cvRound(s.skeleton[0].y))))
        len += s.length;
    return len;
  };
  // (The synthetic paper is flat: its water shows no ripple net and would
  // count as left blank, where no line reaching the land moves.)
  WaterStrokeOptions o;
  o.blank_min_family = 0;
  StrokeSet set = extracted;
  const WaterIdentification id =
      identify_water_strokes(h.image, region, set, {1, 0}, false, o, drawn);
  ASSERT_EQ(id.features.size(), set.strokes.size());
  int cut = 0;
  double furthest = 0;
  for (const auto& s : set.strokes) {
    if (!s.water) continue;
    for (const Vec2& v : s.skeleton) furthest = std::max(furthest, v.x);
  }
  for (const auto& f : id.features) cut += f.reason.rfind("out of the water", 0) == 0;
  const double all_before = lake_length(extracted, true) + lake_length(extracted, false);
  const double all_after = lake_length(set, true) + lake_length(set, false);
  std::printf("%d ends cut off; water reaches x = %.0f; lake strokes %.0f px before, %.0f after\n",
              cut, furthest, all_before, all_after);
  EXPECT_GE(cut, 8);                     // most of the ten ripples
  EXPECT_LT(furthest, 380 + 3.0 + 4.0);  // half width 1.5 + margin 4 beyond the water, and a step
  EXPECT_NEAR(all_after, all_before, 0.05 * all_before);
  EXPECT_GT(lake_length(set, true), 0.5 * all_before);  // the water's part still moves
  // Without cutting, the whole lines move.
  WaterStrokeOptions keep = o;
  keep.trim_margin = -1;
  StrokeSet whole = extracted;
  identify_water_strokes(h.image, region, whole, {1, 0}, false, keep, drawn);
  double whole_furthest = 0;
  for (const auto& s : whole.strokes)
    if (s.water)
      for (const Vec2& v : s.skeleton) whole_furthest = std::max(whole_furthest, v.x);
  EXPECT_GT(whole_furthest, 410);
}

/// Darkens img (CV_8UC3) by the ink map (CV_32F, its size, 0 = paper, 1 = black).
void darken_by(cv::Mat& img, const cv::Mat& ink) {
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      auto& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        p[c] = cv::saturate_cast<uchar>(p[c] * (1.0 - ink.at<float>(y, x)));
    }
}

/// A lake under a long rock: a broad streaky wash band laid along the rock's
/// foot (its ink joins the rock's), and six ripple lines below it.
cv::Mat rock_and_band() {
  cv::Mat img(360, 640, CV_8UC3, cv::Scalar(205, 222, 232));
  cv::Mat ink = cv::Mat::zeros(img.size(), CV_32F);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      float& a = ink.at<float>(y, x);
      // The rock: a long mass of blotchy ink that runs no one way, above the band.
      if (std::hypot((x - 340) / 220.0, (y - 70) / 72.0) < 1)
        a = static_cast<float>(
            0.6 * (0.7 + 0.3 * std::sin(2 * M_PI * x / 9) * std::sin(2 * M_PI * y / 9)));
      // The band: 32 px thick along y = 150 from x = 120 to 560, streaking along.
      if (x >= 120 && x <= 560 && std::abs(y - 150) <= 16) {
        const double taper = std::clamp(std::min(x - 120, 560 - x) / 40.0, 0.0, 1.0);
        const double b = 0.5 * taper * (0.75 + 0.25 * std::sin(2 * M_PI * y / 6));
        if (std::abs(y - 150) <= 16 * taper) a = std::max<float>(a, static_cast<float>(b));
      }
    }
  darken_by(img, ink);
  for (int k = 0; k < 6; ++k) {  // ripples below, 18 px apart
    std::vector<cv::Point> pts;
    const int y = 200 + 18 * k;
    for (int x = 110 + 10 * k; x <= 540 - 8 * k; x += 4)
      pts.emplace_back(x, y + static_cast<int>(std::lround(2.0 * std::sin(x * 0.05 + k))));
    cv::polylines(img, pts, false, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  }
  return img;
}

// A broad wash band laid along a rock's foot has the rock, not water, on one
// side; it is the lake's water all the same (issue 11: Lan Ying's bands along
// the rocks were shores, and the water below them never moved).
TEST(WaterStrokes, AWashBandAlongARocksFootMovesWhileTheRockStays) {
  const cv::Mat img = rock_and_band();
  const cv::Mat region(img.size(), CV_8U, cv::Scalar(255));
  const StrokeSet extracted = extract_strokes(img, {}, {});
  ASSERT_EQ(extracted.obstacles.size(), 1u);  // the rock
  auto band_of = [](const StrokeSet& set) {
    int best = -1;
    for (std::size_t k = 0; k < set.strokes.size(); ++k)
      if (set.strokes[k].mean_width >= 20 &&
          (best < 0 || set.strokes[k].length > set.strokes[best].length))
        best = static_cast<int>(k);
    return best;
  };
  StrokeSet set = extracted;
  const WaterIdentification id = identify_water_strokes(img, region, set, {1, 0}, false);
  const int band = band_of(set);
  ASSERT_GE(band, 0);
  EXPECT_GT(set.strokes[band].length, 300);
  EXPECT_TRUE(set.strokes[band].water) << id.features[band].reason;
  std::printf("band: %.0f px long, %.1f px wide; water on its poorer side %.2f, clutter %.3f\n",
              set.strokes[band].length, set.strokes[band].mean_width, id.features[band].sides,
              id.features[band].clutter);
  int ripples = 0;
  for (const auto& s : set.strokes) ripples += s.water && s.mean_width < 8 && s.length > 200;
  EXPECT_GE(ripples, 5);
  for (const auto& s : set.strokes) {  // nothing on the rock moves
    Vec2 c;
    for (const Vec2& v : s.skeleton) c += v;
    c = c / static_cast<double>(s.skeleton.size());
    const bool on_rock = std::hypot((c.x - 340) / 220.0, (c.y - 70) / 72.0) < 0.9;
    EXPECT_FALSE(on_rock && s.water) << "a stroke on the rock moves";
  }
  // Judged as a line, it has land (the rock) on one side, and the rock's ink
  // round it is clutter.
  WaterStrokeOptions lines;
  lines.wash_width = 0;
  lines.broad_band_width = 0;
  StrokeSet as_lines = extracted;
  const WaterIdentification li =
      identify_water_strokes(img, region, as_lines, {1, 0}, false, lines);
  EXPECT_FALSE(as_lines.strokes[band].water);
  EXPECT_LT(li.features[band].sides, lines.min_sides);
  EXPECT_GT(li.features[band].clutter, lines.max_clutter);
}

/// A lake's last band before its bank: six ripple lines, below them a broad
/// streaky wash band (46 px thick along y = 200 from x = 100 to 560) or, with
/// outline, a 3-px bank outline there instead, and below it a bank of
/// foliage dots (land that is no ink mass: clutter).
cv::Mat band_before_a_bank(bool outline) {
  cv::Mat img(380, 660, CV_8UC3, cv::Scalar(205, 222, 232));
  cv::Mat ink = cv::Mat::zeros(img.size(), CV_32F);
  if (!outline)
    for (int y = 176; y <= 224; ++y)
      for (int x = 100; x <= 560; ++x) {
        const double taper = std::clamp(std::min(x - 100, 560 - x) / 40.0, 0.0, 1.0);
        if (std::abs(y - 200) <= 23 * taper)
          ink.at<float>(y, x) =
              static_cast<float>(0.45 * taper * (0.75 + 0.25 * std::sin(2 * M_PI * y / 6)));
      }
  std::mt19937 engine(7);
  std::uniform_real_distribution<double> jitter(-2.5, 2.5);
  for (int y = 236; y < 370; y += 9)
    for (int x = 60; x < 620; x += 9)
      cv::circle(ink, {x + static_cast<int>(jitter(engine)), y + static_cast<int>(jitter(engine))},
                 3, cv::Scalar(0.7), cv::FILLED, cv::LINE_AA);
  darken_by(img, ink);
  for (int k = 0; k < 6; ++k) {
    std::vector<cv::Point> pts;
    for (int x = 110 + 10 * k; x <= 540 - 8 * k; x += 4)
      pts.emplace_back(x,
                       60 + 18 * k + static_cast<int>(std::lround(2.0 * std::sin(x * 0.05 + k))));
    cv::polylines(img, pts, false, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  }
  if (outline) cv::line(img, {100, 210}, {560, 210}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  return img;
}

// A band broader than the side test's reach is the water's own surface, and
// the lake's last band has the bank on one side; a bank's outline there is
// still a shore (issue 11: on Lan Ying's lake scanned darker, 255 x^1.3, its
// 42-px band read as a shore and the painted water moving fell to 33 %).
TEST(WaterStrokes, TheLakesLastBroadBandBeforeItsBankMovesWhileTheBanksOutlineStays) {
  auto longest = [](const StrokeSet& set, double min_width) {
    int best = -1;
    for (std::size_t k = 0; k < set.strokes.size(); ++k)
      if (set.strokes[k].mean_width >= min_width &&
          std::abs(set.strokes[k].skeleton.front().y - 205) < 20 &&
          (best < 0 || set.strokes[k].length > set.strokes[best].length))
        best = static_cast<int>(k);
    return best;
  };
  auto judge = [&](bool outline, double broad_band_width) {
    const cv::Mat img = band_before_a_bank(outline);
    const cv::Mat region(img.size(), CV_8U, cv::Scalar(255));
    StrokeSet set = extract_strokes(img, {}, {});
    WaterStrokeOptions o;
    o.broad_band_width = broad_band_width;
    const WaterIdentification id = identify_water_strokes(img, region, set, {1, 0}, false, o);
    const int k = longest(set, outline ? 0 : 28);
    EXPECT_GE(k, 0);
    if (k < 0) return std::pair<bool, std::string>{false, "none"};
    EXPECT_GT(set.strokes[k].length, 300);
    int ripples = 0;
    for (const auto& s : set.strokes) ripples += s.water && s.mean_width < 8 && s.length > 200;
    EXPECT_GE(ripples, 4);
    std::printf("%s, broad_band_width %.0f: %.0f px long, %.1f px wide; sides %.2f -> %s\n",
                outline ? "outline" : "band", broad_band_width, set.strokes[k].length,
                set.strokes[k].mean_width, id.features[k].sides,
                id.features[k].reason.empty() ? "water" : id.features[k].reason.c_str());
    return std::pair{set.strokes[k].water, id.features[k].reason};
  };
  const double broad = WaterStrokeOptions{}.broad_band_width;
  EXPECT_TRUE(judge(false, broad).first);
  // Judged by its poorer side, the band is a shore.
  const auto as_line = judge(false, 0);
  EXPECT_FALSE(as_line.first);
  EXPECT_EQ(as_line.second, "a shore (land on one side)");
  // A bank's outline is no band.
  const auto outline = judge(true, broad);
  EXPECT_FALSE(outline.first);
}

/// A dashed horizontal line (five 60-px pieces, 14 px gaps) at height y.
void dashed_line(cv::Mat& img, int y) {
  for (int k = 0; k < 5; ++k)
    cv::line(img, {100 + 74 * k, y}, {160 + 74 * k, y}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
}

// The pieces of one broken line lie end to end, not beside each other: a
// roof ridge or a boat's hull drawn in pieces is no family of itself
// (issue 11: on Lan Ying's lake a roof ridge below the water moved so).
TEST(WaterStrokes, ThePiecesOfOneBrokenLineAreNoFamily) {
  cv::Mat alone(320, 600, CV_8UC3, cv::Scalar(205, 222, 232));
  dashed_line(alone, 160);
  const cv::Mat region(alone.size(), CV_8U, cv::Scalar(255));
  StrokeSet one = extract_strokes(alone, {}, {});
  ASSERT_GE(one.strokes.size(), 4u);
  const WaterIdentification id = identify_water_strokes(alone, region, one, {1, 0}, false);
  for (std::size_t k = 0; k < one.strokes.size(); ++k) {
    EXPECT_FALSE(one.strokes[k].water) << "piece " << k;
    EXPECT_EQ(id.features[k].reason, "isolated") << "piece " << k;
  }
  // Two such lines 16 px apart back each other: a family.
  cv::Mat pair = alone.clone();
  dashed_line(pair, 176);
  StrokeSet two = extract_strokes(pair, {}, {});
  identify_water_strokes(pair, region, two, {1, 0}, false);
  int water = 0;
  for (const auto& s : two.strokes) water += s.water;
  EXPECT_GE(water, 8) << "of " << two.strokes.size();
}

// A family is strokes that are water together. A short dash beside a long
// lone line is backed by it over all its length, but the line, backed over
// a tenth of its own, is isolated, so the dash has no family either (on Wang
// Ximeng's lake the edge of a spit moved so, beside shore lines that stay).
TEST(WaterStrokes, AStrokeBackedOnlyByStrokesThatStayIsNoFamily) {
  cv::Mat img(320, 700, CV_8UC3, cv::Scalar(205, 222, 232));
  cv::line(img, {80, 160}, {620, 160}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  cv::line(img, {300, 176}, {360, 176}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  const cv::Mat region(img.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(img, {}, {});
  ASSERT_EQ(set.strokes.size(), 2u);
  const WaterIdentification id = identify_water_strokes(img, region, set, {1, 0}, false);
  const std::size_t dash = set.strokes[0].length < set.strokes[1].length ? 0 : 1;
  EXPECT_GT(id.features[dash].family, 0.9);       // backed along all its length ...
  EXPECT_LT(id.features[1 - dash].family, 0.25);  // ... by a line that is isolated
  EXPECT_EQ(id.features[1 - dash].reason, "isolated");
  EXPECT_EQ(id.features[dash].reason, "isolated (its family is not water)");
  EXPECT_EQ(id.water_strokes, 0);
  // Three dashes beside each other are a family of water (with the blank
  // water's rule off: on bare paper they are a small family, below).
  cv::Mat three(320, 700, CV_8UC3, cv::Scalar(205, 222, 232));
  for (int y : {144, 160, 176})
    cv::line(three, {300, y}, {360, y}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
  StrokeSet set3 = extract_strokes(three, {}, {});
  WaterStrokeOptions any_family;
  any_family.blank_min_family = 0;
  EXPECT_EQ(identify_water_strokes(three, region, set3, {1, 0}, false, any_family).water_strokes,
            3);
}

// A line that extraction cut where a second stroke begins (a pale thin one
// tip to tip with a darker broad one) is judged as the one line it was: a
// dash beside the pale piece backs about half of that piece (its samples
// within 40 px) but under a quarter of the line, so neither piece has a family (Zhao Mengfu's marsh
// turned 270 deg moved two strokes, 332 units of ink, when the pieces were judged apart).
TEST(WaterStrokes, ThePiecesOfOneCutLineAreJudgedAsTheLine) {
  cv::Mat img(320, 700, CV_8UC3, cv::Scalar(205, 222, 232));
  cv::line(img, {80, 160}, {300, 160}, cv::Scalar(150, 160, 168), 3, cv::LINE_AA);
  cv::line(img, {292, 160}, {660, 160}, cv::Scalar(80, 90, 100), 5, cv::LINE_AA);
  cv::line(img, {200, 176}, {250, 176}, cv::Scalar(150, 160, 168), 3, cv::LINE_AA);
  const cv::Mat region(img.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(img, {}, {});
  ASSERT_EQ(set.strokes.size(), 3u);
  int pale = -1, dark = -1;
  for (int k = 0; k < 3; ++k) {
    const SkeletalStroke& s = set.strokes[k];
    const double x0 = std::min(s.skeleton.front().x, s.skeleton.back().x);
    const double y = s.skeleton.front().y;
    if (y > 170) continue;  // the dash
    (x0 < 150 ? pale : dark) = k;
  }
  ASSERT_GE(pale, 0);
  ASSERT_GE(dark, 0);
  const WaterIdentification id = identify_water_strokes(img, region, set, {1, 0}, false);
  EXPECT_LT(id.features[pale].family, 0.25);
  EXPECT_NEAR(id.features[pale].family, id.features[dark].family, 1e-9);
  EXPECT_EQ(id.features[pale].reason, "isolated");
  EXPECT_EQ(id.features[dark].reason, "isolated");
  EXPECT_EQ(id.water_strokes, 0);
}

// Water left blank (bare paper, no ripple net) takes no families that reach
// the land: a marsh's sandbar and bank lines run on into their banks (Zhao
// Mengfu's blank river, turned and mirrored, moved up to 998 units of them;
// with a generous rectangle over its banks, families of 9 and 13). Three or
// five such dashes stay still unless blank_min_family is at most their
// number; three out in the open water move, and so do three on water whose
// paper shows a ripple net.
TEST(WaterStrokes, WaterLeftBlankTakesNoFamiliesFromTheLand) {
  const cv::Mat region(320, 700, CV_8U, cv::Scalar(255));
  auto dashes = [](int count, bool net, bool bank) {
    cv::Mat img(320, 700, CV_8UC3, cv::Scalar(205, 222, 232));
    if (net)  // a net of short horizontal dashes over the whole water, too short for strokes
      for (int y = 5; y < 320; y += 10)
        for (int x = (y / 10 % 2) * 7; x < 700; x += 14)
          cv::line(img, {x, y}, {x + 4, y}, cv::Scalar(130, 145, 155), 2);
    for (int k = 0; k < count; ++k)
      cv::line(img, {290, 128 + 16 * k}, {bank ? 374 : 350, 128 + 16 * k}, cv::Scalar(80, 90, 100),
               3, cv::LINE_AA);
    return img;
  };
  struct Case {
    int count;
    bool net, bank;
    int water;
    int min_family = WaterStrokeOptions().blank_min_family;
  };
  // The bank: the land right of x = 360 (the water drawn by hand), the dashes running into it.
  cv::Mat drawn = region.clone();
  drawn.colRange(360, 700).setTo(0);
  for (const Case c :
       {Case{3, false, true, 0}, Case{5, false, true, 0}, Case{5, false, true, 5, 5},
        Case{5, false, true, 0, 6}, Case{3, false, false, 3}, Case{3, true, true, 3}}) {
    const cv::Mat img = dashes(c.count, c.net, c.bank);
    StrokeSet set = extract_strokes(img, {}, {});
    WaterStrokeOptions o;
    o.blank_min_family = c.min_family;
    const WaterIdentification id =
        identify_water_strokes(img, region, set, {1, 0}, false, o, c.bank ? drawn : cv::Mat());
    const double ink =
        cv::countNonZero(id.ink & id.water) / std::max(1.0, 1.0 * cv::countNonZero(id.water));
    std::printf(
        "%d dashes%s%s (blank_min_family %d): ink %.3f of the water, net %.3f, %s, %d water "
        "strokes of %zu\n",
        c.count, c.net ? " on a ripple net" : "", c.bank ? " into a bank" : " in open water",
        c.min_family, ink, id.net, id.painted ? "painted" : "blank", id.water_strokes,
        set.strokes.size());
    EXPECT_EQ(id.painted, c.net) << c.count;
    EXPECT_EQ(id.water_strokes, c.water) << c.count << c.net << c.bank << c.min_family;
    if (c.water == 0) {
      int told = 0;
      for (const auto& f : id.features)
        told += f.reason == "a family reaching the land on water left blank";
      EXPECT_EQ(told, c.count);
    }
  }
  // The region's edge is no land: three dashes cut by the user's rectangle still move.
  const cv::Mat img = dashes(3, false, true);
  StrokeSet set = extract_strokes(img, {}, {});
  const cv::Mat cut = drawn.clone();  // the region ends at x = 360, the water unestimated there
  const WaterIdentification id = identify_water_strokes(img, cut, set, {1, 0}, false);
  int water = 0;
  for (const auto& s : set.strokes) water += s.water;
  std::printf("3 dashes cut by the region's edge: %d water strokes of %zu\n", water,
              set.strokes.size());
  EXPECT_FALSE(id.painted);
  EXPECT_EQ(water, 3);
}

// Water told painted by its net, whose lines are mostly refused (a marsh's
// strata running into the bank, isolated from each other) is left blank
// (strata_ink, strata_cover): the dashes reaching the bank stay still too.
// A lake whose ripple family carries most of the lines stays painted, and
// so does a net whose short marks are most of its ink.
TEST(WaterStrokes, StrataOnWaterToldPaintedStayStill) {
  const cv::Mat region(320, 700, CV_8U, cv::Scalar(255));
  cv::Mat drawn = region.clone();  // the bank: the land right of x = 360
  drawn.colRange(360, 700).setTo(0);
  auto painting = [](const std::vector<int>& strata, int ripples) {
    cv::Mat img(320, 700, CV_8UC3, cv::Scalar(205, 222, 232));
    // A net of short horizontal dashes over the whole water, too short for strokes.
    for (int y = 5; y < 320; y += 10)
      for (int x = (y / 10 % 2) * 7; x < 700; x += 14)
        cv::line(img, {x, y}, {x + 4, y}, cv::Scalar(130, 145, 155), 2);
    for (int k = 0; k < 3; ++k)  // three dashes running into the bank
      cv::line(img, {290, 128 + 16 * k}, {374, 128 + 16 * k}, cv::Scalar(80, 90, 100), 3,
               cv::LINE_AA);
    for (const int y : strata)  // long lines into the bank, too far apart for a family
      cv::line(img, {20, y}, {374, y}, cv::Scalar(80, 90, 100), 3, cv::LINE_AA);
    for (int k = 0; k < ripples; ++k)  // a family of ripple lines out in the water
      cv::line(img, {100, 190 + 12 * k}, {330, 190 + 12 * k}, cv::Scalar(80, 90, 100), 3,
               cv::LINE_AA);
    return img;
  };
  struct Case {
    std::vector<int> strata;
    int ripples;
    double strata_ink;
    bool painted;
    int water;
  };
  for (const Case& c :
       {Case{{}, 0, 0.1, true, 3}, Case{{20, 75, 215, 290}, 0, 0.1, false, 0},
        Case{{20, 75, 215, 290}, 0, 0, true, 3}, Case{{20, 75}, 9, 0.1, true, 12}}) {
    const cv::Mat img = painting(c.strata, c.ripples);
    StrokeSet set = extract_strokes(img, {}, {});
    WaterStrokeOptions o;
    o.strata_ink = c.strata_ink;
    const WaterIdentification id =
        identify_water_strokes(img, region, set, {1, 0}, false, o, drawn);
    std::printf(
        "%zu strata, %d ripples (strata_ink %.1f): ink %.3f of the water, the water strokes "
        "carry %.3f of the lines, net %.3f, %s, %d water strokes of %zu\n",
        c.strata.size(), c.ripples, c.strata_ink, id.ink_fraction, id.stroke_cover, id.net,
        id.painted ? "painted" : "blank", id.water_strokes, set.strokes.size());
    EXPECT_EQ(id.painted, c.painted) << c.strata.size() << " " << c.ripples << " " << c.strata_ink;
    EXPECT_EQ(id.water_strokes, c.water)
        << c.strata.size() << " " << c.ripples << " " << c.strata_ink;
  }
}

/// A lake of ripple lines with a boat in a calm band across its middle: a
/// hull drawn along the flow in three staggered pieces (each backing the
/// next, like Wang Ximeng's largest boat) and a figure standing at its stern,
/// a compact blob of ink the water mask cuts out as an object.
struct BoatInALake {
  cv::Mat image;
  cv::Rect boat;  ///< the hull's pieces and the figure
  cv::Point stake{500, 81};
};

BoatInALake boat_in_a_lake() {
  BoatInALake b;
  b.image = cv::Mat(440, 720, CV_8UC3, cv::Scalar(205, 222, 232));
  const cv::Scalar ink(80, 90, 100);
  for (int k = 0; k < 12; ++k) {  // ripples 14 px apart, none within 50 px of the hull
    const int y = 60 + 14 * k + (k >= 6 ? 150 : 0);
    std::vector<cv::Point> pts;
    for (int x = 80; x <= 640; x += 4)
      pts.emplace_back(x, y + static_cast<int>(std::lround(2.0 * std::sin(x * 0.05 + k))));
    cv::polylines(b.image, pts, false, ink, 3, cv::LINE_AA);
  }
  const int y = 200;
  cv::line(b.image, {250, y}, {320, y}, ink, 3, cv::LINE_AA);
  cv::line(b.image, {300, y + 10}, {370, y + 10}, ink, 3, cv::LINE_AA);
  cv::line(b.image, {350, y}, {420, y}, ink, 3, cv::LINE_AA);
  cv::ellipse(b.image, {431, y - 8}, {7, 10}, 0, 0, 360, ink, cv::FILLED, cv::LINE_AA);
  b.boat = {244, y - 22, 200, 36};
  // A stake standing among the upper ripples: an island too, but the lines
  // passing it are a family of six.
  cv::ellipse(b.image, b.stake, {4, 5}, 0, 0, 360, ink, cv::FILLED, cv::LINE_AA);
  return b;
}

// A boat's hull drawn along the flow backs itself as a family of a few
// pieces; the figure standing at its end is an island in the water, so the
// pieces stay still while the lake's ripples move (issue 11: on Wang
// Ximeng's lake the hull's three pieces, 234 units of ink, all of it off the
// water, were the only moving strokes).
TEST(WaterStrokes, ABoatsHullStaysWhileTheRipplesRoundItMove) {
  const BoatInALake b = boat_in_a_lake();
  const cv::Mat region(b.image.size(), CV_8U, cv::Scalar(255));
  auto score = [&](int boat_max_family) {
    StrokeSet set = extract_strokes(b.image, {}, {});
    WaterStrokeOptions o;
    o.boat_max_family = boat_max_family;
    const WaterIdentification id = identify_water_strokes(b.image, region, set, {1, 0}, false, o);
    EXPECT_EQ(id.water.at<uchar>(b.stake), 0);  // the stake is land in the water
    const InsideOutside w = water_inside(set, id, b.boat, "boat's line");
    std::printf("boat_max_family %d: ripples %.0f of %.0f px water, the boat %.0f of %.0f\n",
                boat_max_family, w.out_water, w.out, w.in_water, w.in);
    EXPECT_GT(w.out, 5000);
    EXPECT_GT(w.in, 180);
    return std::pair{w.out_share(), w.in_share()};
  };
  const auto [ripples, hull] = score(WaterStrokeOptions{}.boat_max_family);
  EXPECT_GE(ripples, 0.9);
  EXPECT_LE(hull, 0.05);
  // The lines passing the stake reach it too: they move because they are a
  // family of six (with boat_max_family 6 the upper half stops).
  EXPECT_LE(score(6).first, 0.6);
  // Without the rule the hull's pieces pass every other one.
  const auto [ripples_off, hull_off] = score(0);
  EXPECT_GE(ripples_off, 0.9);
  EXPECT_GE(hull_off, 0.6);
}

TEST(WaterStrokes, UserWaterPolygonOverridesTheEstimate) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  StrokeSet set = extract_strokes(h.image, {}, {});
  cv::Mat drawn = cv::Mat::zeros(h.image.size(), CV_8U);
  drawn(cv::Rect(0, 0, 720, 300)).setTo(255);  // only the lake's upper half is water
  const WaterIdentification id =
      identify_water_strokes(h.image, region, set, {1, 0}, false, {}, drawn);
  EXPECT_EQ(cv::countNonZero(id.water & ~drawn), 0);
  for (const auto& s : set.strokes) {
    if (!s.water) continue;
    for (const Vec2& v : s.skeleton) {
      EXPECT_LT(v.y, 300 + 2 * s.mean_width);
    }
  }
}

// The water's ink is measured as the strokes' was: a project's density and
// segmentation options (here a smoothed density) and its scale (the block,
// the smoothing and the areas) reach the identification, so its ink mask is
// the extraction's. It used the default options whatever the project said
// (all but the thresholds used).
TEST(WaterStrokes, TheWatersInkIsMeasuredWithTheExtractionsDensityOptions) {
  const HandMade h = hand_made();
  const cv::Mat region(h.image.size(), CV_8U, cv::Scalar(255));
  ExtractOptions o;
  o.density.denoise_sigma = 2;
  o.scale = 2;
  StrokeSet set = extract_strokes(h.image, {}, o);
  const WaterIdentification id = identify_water_strokes(h.image, region, set, {1, 0}, false);
  // The extraction's ink: its density and segmentation options with the
  // lengths scaled, its gain and its thresholds as used.
  InkDensity ink = compute_ink_density(h.image, o.effective().density);
  apply_contrast_gain(ink, set.params["density"].value("gain_used", 1.0));
  InkSegmentationOptions so = o.effective().segmentation;
  so.low = set.params["segmentation"].value("low_used", 0.0);
  so.high = set.params["segmentation"].value("high_used", 0.0);
  const cv::Mat expected = segment_ink(ink.density, ink.noise, so).mask;
  const int inked = cv::countNonZero(expected);
  const int differ = cv::countNonZero(expected != id.ink);
  std::printf("ink mask: %d px inked, %d px differ from the extraction's\n", inked, differ);
  ASSERT_GT(inked, 1000);
  EXPECT_LE(differ, inked / 100);
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

/// Fraction of stroke ends within 1 px of an 8 x 8 JPEG block edge (by
/// chance: 1 - (6/8)^2 = 0.44).
double ends_on_block_edges(const StrokeSet& set) {
  int n = 0, hit = 0;
  for (const auto& s : set.strokes)
    for (const Vec2& p : {s.skeleton.front(), s.skeleton.back()}) {
      auto near = [](double v) {
        const double m = std::fmod(v + 0.5, 8.0);
        return std::min(m, 8.0 - m) < 1.0;
      };
      ++n;
      hit += near(p.x) || near(p.y);
    }
  return n ? static_cast<double>(hit) / n : 0;
}

TEST(JpegBlocking, StrokesDoNotBreakAtBlockEdgesOfABlockedScan) {
  // Wang Ximeng's scan shows its JPEG blocks; stroke ends fall on block
  // edges no more often than by chance.
  const test::RealPainting r = test::load_real_painting("wangximeng_lake");
  FlowRegions regions;
  regions.rects.push_back(r.rect);
  const StrokeSet set = extract_strokes(r.painting, regions, {});
  const double f = ends_on_block_edges(set);
  std::printf("%zu strokes: %.3f of their ends lie on 8 x 8 block edges (chance 0.44)\n",
              set.strokes.size(), f);
  ASSERT_GT(set.strokes.size(), 50u);
  EXPECT_LE(f, 0.5);
}

}  // namespace
}  // namespace inkflow
