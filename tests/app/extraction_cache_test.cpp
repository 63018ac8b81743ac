// The stroke cache (app/pipeline/extraction_cache.h): a hit gives back the
// extraction itself, every field to the bit, and other inputs miss.
#include "app/pipeline/extraction_cache.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/pipeline/animation_pipeline.h"
#include "core/image_io.h"
#include "core/stage_cache.h"

namespace inkflow::pipeline {
namespace {

namespace fs = std::filesystem;

void expect_same(const BSpline& a, const BSpline& b) {
  EXPECT_EQ(a.degree, b.degree);
  EXPECT_EQ(a.knots, b.knots);
  ASSERT_EQ(a.control_points.size(), b.control_points.size());
  for (std::size_t i = 0; i < a.control_points.size(); ++i) {
    EXPECT_EQ(a.control_points[i].x, b.control_points[i].x);
    EXPECT_EQ(a.control_points[i].y, b.control_points[i].y);
  }
}

void expect_same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
  }
}

void expect_same(const StrokeSet& a, const StrokeSet& b) {
  EXPECT_EQ(a.image_width, b.image_width);
  EXPECT_EQ(a.image_height, b.image_height);
  EXPECT_EQ(a.params, b.params);
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t k = 0; k < a.strokes.size(); ++k) {
    SCOPED_TRACE("stroke " + std::to_string(k));
    const SkeletalStroke &s = a.strokes[k], &t = b.strokes[k];
    EXPECT_EQ(s.id, t.id);
    expect_same(s.skeleton, t.skeleton);
    EXPECT_EQ(s.width, t.width);
    EXPECT_EQ(s.ink, t.ink);
    EXPECT_EQ(s.connection_points, t.connection_points);
    expect_same(s.skeleton_path, t.skeleton_path);
    expect_same(s.flow_path, t.flow_path);
    expect_same(s.flesh.vertices, t.flesh.vertices);
    expect_same(s.flesh.uv, t.flesh.uv);
    expect_same(s.flesh.skeletal, t.flesh.skeletal);
    EXPECT_EQ(s.flesh.triangles, t.flesh.triangles);
    EXPECT_EQ(s.length, t.length);
    EXPECT_EQ(s.mean_width, t.mean_width);
    EXPECT_EQ(s.ink_density, t.ink_density);
    EXPECT_EQ(s.dry_brush_ratio, t.dry_brush_ratio);
    EXPECT_EQ(s.oscillation.frequency, t.oscillation.frequency);
    EXPECT_EQ(s.oscillation.magnitude, t.oscillation.magnitude);
    EXPECT_EQ(s.oscillation.waves, t.oscillation.waves);
    EXPECT_EQ(s.water, t.water);
    EXPECT_EQ(s.net_arc, t.net_arc);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    expect_same(a.obstacles[k].outline, b.obstacles[k].outline);
    EXPECT_EQ(a.obstacles[k].area, b.obstacles[k].area);
    EXPECT_EQ(a.obstacles[k].max_width, b.obstacles[k].max_width);
  }
}

/// Turns the process's cache on in a fresh folder, and off again after.
struct CacheFolder {
  fs::path dir = fs::temp_directory_path() / "inkflow_extraction_cache_test";
  CacheFolder() {
    fs::remove_all(dir);
    stage_cache().enable(dir.string());
  }
  ~CacheFolder() {
    stage_cache().disable();
    fs::remove_all(dir);
  }
};

TEST(ExtractionCache, AHitIsTheExtractionToTheBit) {
  const cv::Mat painting = read_image_bgr("tests/data/real/lanying_lake.jpg");
  const FlowRegions regions{{Rect{50, 60, 860, 260}}, {}};
  const ExtractOptions options;
  const StrokeSet direct = extract_strokes(painting, regions, options);
  ASSERT_GT(direct.strokes.size(), 50u);
  CacheFolder folder;
  const int stores = stage_cache().stores(), hits = stage_cache().hits();
  const StrokeSet first = cached_extract_strokes(painting, regions, options, nullptr);
  EXPECT_EQ(stage_cache().stores(), stores + 1);
  const StrokeSet second = cached_extract_strokes(painting, regions, options, nullptr);
  EXPECT_EQ(stage_cache().hits(), hits + 1);
  expect_same(direct, first);
  expect_same(direct, second);
  // Another rectangle, other options or another painting are other entries.
  cached_extract_strokes(painting, FlowRegions{{Rect{50, 60, 860, 250}}, {}}, options, nullptr);
  ExtractOptions other = options;
  other.scale = 0.9;
  cached_extract_strokes(painting, regions, other, nullptr);
  cv::Mat changed = painting.clone();
  changed.at<cv::Vec3b>(100, 100)[0] ^= 1;
  cached_extract_strokes(changed, regions, options, nullptr);
  EXPECT_EQ(stage_cache().hits(), hits + 1);
  EXPECT_EQ(stage_cache().stores(), stores + 4);
  // A cut-short entry is a miss: extracted again, the same strokes.
  for (const auto& e : fs::directory_iterator(folder.dir)) fs::resize_file(e.path(), 1000);
  expect_same(direct, cached_extract_strokes(painting, regions, options, nullptr));
  EXPECT_EQ(stage_cache().stores(), stores + 5);
}

/// Whether two masks hold the same pixels.
bool same_mask(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

TEST(ExtractionCache, AWaterHitIsTheIdentificationToTheBit) {
  const cv::Mat painting = read_image_bgr("tests/data/real/lanying_lake.jpg");
  Project p;
  p.regions = {Rect{50, 60, 860, 260}};
  p.field.direction = {1, 0};
  const FlowRegions regions{p.regions, {}};
  const ExtractOptions options;
  NullProgress quiet;
  const StrokeWater direct =
      strokes_and_water(p, "project.json", painting, regions, options, quiet);
  ASSERT_GT(direct.water_strokes, 5);
  ASSERT_GT(cv::countNonZero(direct.water), 10000);
  CacheFolder folder;
  const int stores = stage_cache().stores(), hits = stage_cache().hits();
  const StrokeWater first = strokes_and_water(p, "project.json", painting, regions, options, quiet);
  EXPECT_EQ(stage_cache().stores(), stores + 2);  // the strokes and the water
  const StrokeWater second =
      strokes_and_water(p, "project.json", painting, regions, options, quiet);
  EXPECT_EQ(stage_cache().hits(), hits + 1);  // the water's entry alone
  for (const StrokeWater* w : {&first, &second}) {
    expect_same(direct.strokes, w->strokes);
    EXPECT_TRUE(same_mask(direct.water, w->water));
    EXPECT_TRUE(same_mask(direct.ink, w->ink));
    EXPECT_EQ(direct.water_strokes, w->water_strokes);
    EXPECT_EQ(direct.water_direction.x, w->water_direction.x);
    EXPECT_EQ(direct.water_direction.y, w->water_direction.y);
    EXPECT_EQ(direct.lines.x, w->lines.x);
    EXPECT_EQ(direct.lines.y, w->lines.y);
    EXPECT_EQ(direct.painted, w->painted);
    EXPECT_EQ(direct.painted_near_strokes, w->painted_near_strokes);
    EXPECT_EQ(direct.ink_fraction, w->ink_fraction);
    EXPECT_EQ(direct.still_reasons, w->still_reasons);
  }
  // Another direction is another entry (the strokes' entry serves it).
  Project across = p;
  across.field.direction = {0, 1};
  strokes_and_water(across, "project.json", painting, regions, options, quiet);
  EXPECT_EQ(stage_cache().stores(), stores + 3);
  // A cut-short entry is a miss: told apart again, the same water.
  for (const auto& e : fs::directory_iterator(folder.dir))
    if (e.path().filename().string().rfind("water-", 0) == 0) fs::resize_file(e.path(), 1000);
  const StrokeWater again = strokes_and_water(p, "project.json", painting, regions, options, quiet);
  expect_same(direct.strokes, again.strokes);
  EXPECT_TRUE(same_mask(direct.water, again.water));
}

}  // namespace
}  // namespace inkflow::pipeline
