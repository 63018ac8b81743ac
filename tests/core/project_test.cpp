// The project file: round trip, relative paths, and errors that name the key and the line.
#include "core/project.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

std::string write_text(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "inkflow_project_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

/// A stand-in for the extraction options (core does not know them): two keys.
struct MiniExtraction {
  double min_stroke_length = 8.0;
  struct Masses {
    double max_stroke_width = 20.0;
    template <class V>
    void visit(V& v) {
      v("max_stroke_width", max_stroke_width, {"px", Range::above(0), "mass threshold"});
    }
  } masses;
  template <class V>
  void visit(V& v) {
    v("min_stroke_length", min_stroke_length, {"px", Range::at_least(0), "shortest stroke"});
    v("masses", masses, {"", {}, "masses"});
  }
};
const SectionCheck kExtraction = [](const nlohmann::json& j, const OptionsSource& source) {
  options_from_json<MiniExtraction>(j, source);
};

TEST(Project, RoundTripKeepsEverything) {
  Project p;
  p.file = (fs::temp_directory_path() / "inkflow_project_test" / "a.json").string();
  fs::create_directories(fs::path(p.file).parent_path());
  p.painting = "paintings/lake.jpg";
  p.regions = {{10, 20, 300, 200}};
  p.polygons = {{{0, 0}, {50, 0}, {50, 40}}};
  p.obstacle_mask = "mask.png";
  p.obstacle_polygons = {{{5, 5}, {9, 5}, {9, 9}}};
  p.field.direction = normalized(Vec2(1, 0.25));
  p.field.relation = StrokeRelation::kPerpendicular;
  p.field.nx = 128;
  p.field.fluid.vorticity_epsilon = 0.2;
  p.objects = {ProjectObject{"boat", {{10, 10}, {200, 40}}, 1.0, 12.0, 25.0, false}};
  p.scribbles = {Scribble{{{30, 30}, {90, 35}}, 1.5, 10.0}};
  p.extraction = {{"min_stroke_length", 12.0}};
  p.animation.timeline.seed = 7;
  p.animation.texture.mode = "off";
  write_project(p.file, p);
  const Project q = read_project(p.file, {kExtraction, {}});
  EXPECT_EQ(q.to_json(), p.to_json());
  EXPECT_EQ(q.resolve(q.painting),
            (fs::path(p.file).parent_path() / "paintings/lake.jpg").string());
  EXPECT_EQ(q.field.nx, 128);
  EXPECT_DOUBLE_EQ(q.field.fluid.vorticity_epsilon, 0.2);
  EXPECT_EQ(q.field.relation, StrokeRelation::kPerpendicular);
}

void expect_error(const std::string& text, const std::string& must_mention) {
  const std::string path = write_text("bad.json", text);
  try {
    read_project(path, {kExtraction, {}});
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
    EXPECT_NE(what.find(must_mention), std::string::npos) << what;
  }
}

TEST(Project, UnknownKeysAndWrongTypesNameTheKeyAndLine) {
  expect_error("{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"colour\": 3\n}",
               "line 4: colour");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"field\": {\n  \"max_steps\": "
      "\"many\"\n }\n}",
      "line 5: field/max_steps");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"field\": { \"fluid\": { "
      "\"viscosty\": 1 } }\n}",
      "line 4: field/fluid/viscosty");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"extraction\": {\n \"masses\": "
      "{\"max_stroke_widht\": 3}}\n}",
      "line 5: extraction/masses/max_stroke_widht");
  expect_error("{\"inkflow_project\": 1, \"painting\": \"a.jpg\", \"regions\": [[1, 2, 3]]}",
               "regions/0");
  expect_error("{\"inkflow_project\": 1, \"painting\": \"a.jpg\", \"direction\": [0, 0]}",
               "direction");
  expect_error("{\"inkflow_project\": 1, \"painting\": \"a.jpg\", \"relation\": \"sideways\"}",
               "relation");
  expect_error("{\"inkflow_project\": 1}", "painting");
  expect_error("{\"painting\": \"a.jpg\"}", "inkflow_project");
  expect_error(
      "{\"inkflow_project\": 1, \"painting\": \"a.jpg\",\n \"objects\": [{\"path\": [[0, 0]]}]}",
      "line 2: objects/0/path");
  expect_error("{ \"inkflow_project\": 1, ", "line 1");
  // Values out of range, unknown choices and broken rules name the key and its line.
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"animation\": {\n  "
      "\"timeline\": {\n   \"max_gain\": 9\n  }\n }\n}",
      "line 6: animation/timeline/max_gain: must lie in [1, 4]");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"animation\": "
      "{\"texture\": {\"mode\": \"sometimes\"}}\n}",
      "line 4: animation/texture/mode: must be one of auto, on or off");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"animation\": "
      "{\"timeline\": {\"fading\": {\n\"max_period\": 41}}}\n}",
      "line 5: animation/timeline/fading/max_period: must be >= base_period");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"field\": {\n  \"grid\": "
      "[1, 64]\n }\n}",
      "line 5: field/grid: must lie in [2, 4096]");
  expect_error(
      "{\n \"inkflow_project\": 1,\n \"painting\": \"a.jpg\",\n \"extraction\": {\n "
      "\"masses\": {\"max_stroke_width\": -3}}\n}",
      "line 5: extraction/masses/max_stroke_width: must be > 0");
}

}  // namespace
}  // namespace inkflow
