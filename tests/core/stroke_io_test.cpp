#include "core/stroke_io.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace inkflow {
namespace {

StrokeSet sample_set() {
  StrokeSet set;
  set.image_width = 100;
  set.image_height = 80;
  set.regions = {{0, 0, 100, 80}};
  SkeletalStroke s;
  s.id = 7;
  s.skeleton = {{10, 10}, {20, 12}, {30, 10}};
  s.width = {2, 3, 2};
  s.ink = {0.5, 0.6, 0.5};
  s.connection_points = {0, 2};
  s.skeleton_path = fit_line(s.skeleton);
  s.flow_path = fit_line(s.skeleton);
  s.flesh.vertices = {{10, 9}, {10, 11}, {20, 11}};
  s.flesh.uv = {{0.1, 0.1}, {0.1, 0.2}, {0.2, 0.2}};
  s.flesh.skeletal = {{0, 1}, {0, -1}, {10, 1}};
  s.flesh.triangles = {{0, 1, 2}};
  s.length = 20.4;
  s.oscillation = {0.01, 2.0, 0.2};
  set.strokes.push_back(s);
  return set;
}

TEST(StrokeIo, RoundTrip) {
  const StrokeSet set = sample_set();
  const StrokeSet back = strokes_from_json(strokes_to_json(set), "test");
  ASSERT_EQ(back.strokes.size(), 1u);
  const auto& s = back.strokes[0];
  EXPECT_EQ(s.id, 7);
  EXPECT_EQ(s.skeleton.size(), 3u);
  EXPECT_DOUBLE_EQ(s.width[1], 3.0);
  EXPECT_EQ(s.flow_path.degree, 1);
  EXPECT_EQ(s.flesh.triangles.size(), 1u);
  EXPECT_NEAR(s.oscillation.magnitude, 2.0, 1e-9);
  EXPECT_EQ(back.regions[0], (Rect{0, 0, 100, 80}));
}

TEST(StrokeIo, ANetArcFlagRoundTripsAndIsWrittenOnlyWhenSet) {
  StrokeSet set = sample_set();
  nlohmann::json doc = strokes_to_json(set);
  EXPECT_FALSE(doc["strokes"][0].contains("net_arc"));
  EXPECT_FALSE(strokes_from_json(doc, "test").strokes[0].net_arc);
  set.strokes[0].net_arc = true;
  doc = strokes_to_json(set);
  EXPECT_TRUE(strokes_from_json(doc, "test").strokes[0].net_arc);
  doc["strokes"][0]["net_arc"] = 1;
  try {
    strokes_from_json(doc, "s.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: strokes[0]: net_arc"), std::string::npos)
        << e.what();
  }
}

TEST(StrokeIo, WidthCountMismatchNamesTheKey) {
  auto doc = strokes_to_json(sample_set());
  doc["strokes"][0]["width"] = {1.0, 2.0};
  try {
    strokes_from_json(doc, "s.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: strokes[0]: width"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("expected 3"), std::string::npos) << e.what();
  }
}

TEST(StrokeIo, PointOutsideImageIsRejected) {
  auto doc = strokes_to_json(sample_set());
  doc["strokes"][0]["skeleton"][1] = {500.0, 10.0};
  EXPECT_THROW(strokes_from_json(doc, "s.json"), InputError);
}

TEST(StrokeIo, MissingImageIsRejected) {
  auto doc = strokes_to_json(sample_set());
  doc.erase("image");
  EXPECT_THROW(strokes_from_json(doc, "s.json"), InputError);
}

}  // namespace
}  // namespace inkflow
