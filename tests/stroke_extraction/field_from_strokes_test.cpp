// The flow field built from extracted strokes against the synthetic
// generator's known flow (issue 3, "Measured"): mean angle over water cells,
// within 2.5 rock radii of a rock and within 4 core radii of the whirl, and
// the uniform field V_global as the baseline.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "core/field/build_field.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/water_strokes.h"
#include "tests/stroke_extraction/field_scoring.h"

namespace inkflow {
namespace {

struct Totals {
  double water = 0, rocks = 0, whirl = 0, lee = 0, uw = 0, ur = 0, uh = 0, ul = 0;
  int n = 0, nr = 0, nh = 0, nl = 0;
};

/// water_only: as `inkflow field` and `animate` run, only the strokes
/// identify_water_strokes tells as the water's shape the field.
void score_seed(const SynthOptions& so, Totals& t, bool water_only = false) {
  const SynthPainting p = generate_synthetic_painting(so);
  StrokeSet set = extract_strokes(p.image, {}, {});
  if (water_only) {
    cv::Mat region = cv::Mat::zeros(p.image.size(), CV_8U);
    const Rect& fr = p.truth.flow_region;
    region(cv::Rect(fr.x, fr.y, fr.width, fr.height)).setTo(255);
    identify_water_strokes(p.image, region, set, p.truth.flow.direction, false);
    std::erase_if(set.strokes, [](const SkeletalStroke& s) { return !s.water; });
  }
  FieldOptions fo;
  fo.direction = p.truth.flow.direction;
  NullProgress np;
  const FieldResult r =
      build_field(set, p.truth.flow_region, obstacle_mask_from_strokes(set), {}, fo, np);
  const FieldScore s = score_field(r.field, p.truth.flow, p.obstacle_mask);
  const FieldScore u =
      score_field(uniform_field(r.field, fo.direction), p.truth.flow, p.obstacle_mask);
  std::printf(
      "seed %llu: water %.1f (uniform %.1f)  rocks %.1f (%.1f)  whirl %.1f (%.1f)  lee %.1f "
      "(%.1f, %d cells)  circulating regions %zu\n",
      static_cast<unsigned long long>(so.seed), s.water_deg, u.water_deg, s.rocks_deg, u.rocks_deg,
      s.whirl_deg, u.whirl_deg, s.lee_deg, u.lee_deg, s.lee_cells, r.regions.size());
  if (s.lee_cells) t.lee += s.lee_deg, t.ul += u.lee_deg, ++t.nl;
  t.water += s.water_deg, t.uw += u.water_deg, ++t.n;
  if (s.rock_cells) t.rocks += s.rocks_deg, t.ur += u.rocks_deg, ++t.nr;
  if (s.whirl_cells) t.whirl += s.whirl_deg, t.uh += u.whirl_deg, ++t.nh;
}

/// The test paintings: seeds 41-44 clean with 60 strokes, 51-52 dense + aged.
Totals score_test_paintings(bool water_only) {
  Totals t;
  for (std::uint64_t seed : {41, 42, 43, 44}) {
    SynthOptions so;
    so.seed = seed;
    so.strokes = 60;
    score_seed(so, t, water_only);
  }
  for (std::uint64_t seed : {51, 52}) score_seed(SynthOptions::dense_aged(seed), t, water_only);
  return t;
}

TEST(FieldFromStrokes, MatchesTheKnownFlow) {
  const Totals t = score_test_paintings(false);
  ASSERT_GT(t.nr, 0);
  ASSERT_GT(t.nh, 0);
  std::printf(
      "mean: water %.2f (uniform %.2f), rocks %.2f (%.2f), whirl %.2f (%.2f), lee %.2f (%.2f)\n",
      t.water / t.n, t.uw / t.n, t.rocks / t.nr, t.ur / t.nr, t.whirl / t.nh, t.uh / t.nh,
      t.nl ? t.lee / t.nl : 0.0, t.nl ? t.ul / t.nl : 0.0);
  EXPECT_LE(t.water / t.n, 6.0);
  // Beside the rocks: 8.23 deg before their outlines were trimmed to the
  // ink's half-density edge (cells of the soft fringe were solid, still).
  EXPECT_LE(t.rocks / t.nr, 8.0);
  EXPECT_LE(t.whirl / t.nh, 25.0);
  // In the lee between the rock and its whirl the water turns with the eddy
  // and slows behind the rock (issue 11 asks for 12 deg: 23.9 before the
  // whirl's 1/r decay, 17.1 before the projected stream through the region,
  // 11.7 before the trimmed rock outlines).
  ASSERT_GT(t.nl, 0);
  EXPECT_LE(t.lee / t.nl, 11.0);
  // Beat the uniform field where it matters.
  EXPECT_LT(t.rocks / t.nr, t.ur / t.nr - 5.0);
  EXPECT_LT(t.whirl / t.nh, t.uh / t.nh - 15.0);
}

TEST(FieldFromStrokes, MatchesTheKnownFlowFromTheWaterStrokesAlone) {
  // The whirl's rings run across the flow and curl; told as objects or
  // shores they were dropped with the other non-water ink and the whirl with
  // them (whirl 40-54 deg on held-out paintings through the command line).
  const Totals t = score_test_paintings(true);
  ASSERT_GT(t.nh, 0);
  ASSERT_GT(t.nl, 0);
  std::printf("water strokes alone, mean: water %.2f, rocks %.2f, whirl %.2f, lee %.2f\n",
              t.water / t.n, t.rocks / t.nr, t.whirl / t.nh, t.lee / t.nl);
  EXPECT_LE(t.water / t.n, 6.0);
  EXPECT_LE(t.rocks / t.nr, 8.0);  // 8.45 untrimmed
  EXPECT_LE(t.whirl / t.nh, 25.0);
  EXPECT_LE(t.lee / t.nl, 11.0);  // 11.77 untrimmed
}

}  // namespace
}  // namespace inkflow
