// The one-schema mechanism (issue 12): JSON, reading with line-numbered
// errors, validation and the documentation table all come from visit().
#include "core/options_schema.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_lines.h"

namespace inkflow {
namespace {

enum class Shape { kRound, kSquare };

struct Inner {
  int count = 3;
  template <class V>
  void visit(V& v) {
    v("count", count, {"", Range::between(1, 9), "how many"});
  }
};

struct Toy {
  double width = 2.5;
  bool on = true;
  std::string mode = "auto";
  Shape shape = Shape::kRound;
  int nx = 4, ny = 5;
  double lo = 1, hi = 2;
  bool a = true, b = false;
  Inner inner;
  template <class V>
  void visit(V& v) {
    v("width", width, {"px", Range::above(0), "a width"});
    v("on", on, {"", {}, "a switch"});
    v.choice("mode", mode, {"auto", "on", "off"}, {"", {}, "a mode"});
    v.choice("shape", shape, {{"round", Shape::kRound}, {"square", Shape::kSquare}},
             {"", {}, "a shape"});
    v.pair("grid", nx, ny, {"cells", Range::between(2, 64), "a grid"});
    v("lo", lo, {"", Range::any(), "low"});
    v("hi", hi, {"", Range::any(), "high"});
    v.rule(hi >= lo, "hi", "must be >= lo");
    v.group("flags", [&](auto& g) {
      g("a", a, {"", {}, "flag a"});
      g("b", b, {"", {}, "flag b"});
    });
    v("inner", inner, {"", {}, "nested"});
  }
};

std::string error_of(const nlohmann::json& j) {
  try {
    options_from_json<Toy>(j, "toy.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Reach {
  double radius = 4;
  template <class V>
  void visit(V& v) {
    v("radius", radius, {"px", Range::any(), "a nested length"});
  }
};

struct Lengths {
  double reach = 10, margin = -1, ratio = 0.5, angle = 30, area = 40;
  int cells = 3, width = 5;
  Reach nested;
  template <class V>
  void visit(V& v) {
    v("reach", reach, {"px", Range::any(), "a length"});
    v("margin", margin, {"px", Range::any(), "a length, < 0 = never"});
    v("ratio", ratio, {"", Range::any(), "a ratio"});
    v("angle", angle, {"deg", Range::any(), "an angle"});
    v("area", area, {"px^2", Range::any(), "an area"});
    v("cells", cells, {"cells", Range::any(), "a count"});
    v("width", width, {"px", Range::any(), "a whole length"});
    v("nested", nested, {"", {}, "nested"});
  }
};

TEST(OptionsSchema, ScaledLengthsMultiplyPixelsAndAreasOnly) {
  const Lengths s = scaled_lengths(Lengths{}, 1.5);
  EXPECT_DOUBLE_EQ(s.reach, 15);
  EXPECT_DOUBLE_EQ(s.margin, -1.5);  // still "never"
  EXPECT_DOUBLE_EQ(s.ratio, 0.5);
  EXPECT_DOUBLE_EQ(s.angle, 30);
  EXPECT_DOUBLE_EQ(s.area, 90);
  EXPECT_EQ(s.cells, 3);
  EXPECT_EQ(s.width, 8);  // 7.5 rounded
  EXPECT_DOUBLE_EQ(s.nested.radius, 6);
  const Toy t = scaled_lengths(Toy{}, 2);
  EXPECT_DOUBLE_EQ(t.width, 5);
  EXPECT_EQ(t.nx, 4);  // a grid in cells
  EXPECT_EQ(t.inner.count, 3);
}

TEST(OptionsSchema, RoundTripsEveryKindOfField) {
  Toy t;
  t.width = 7;
  t.mode = "off";
  t.shape = Shape::kSquare;
  t.nx = 9;
  t.b = true;
  t.inner.count = 8;
  const nlohmann::json j = options_to_json(t);
  EXPECT_EQ(j["shape"], "square");
  EXPECT_EQ(j["grid"], nlohmann::json::array({9, 5}));
  EXPECT_EQ(j["flags"]["b"], true);
  EXPECT_EQ(j["inner"]["count"], 8);
  const Toy back = options_from_json<Toy>(j, "toy.json");
  EXPECT_EQ(options_to_json(back), j);
  // Keys absent keep the defaults given.
  Toy d;
  d.width = 11;
  EXPECT_EQ(options_from_json<Toy>(nlohmann::json::object(), "x", d).width, 11);
}

TEST(OptionsSchema, BadValuesNameTheKeyAndTheProblem) {
  EXPECT_NE(error_of({{"widht", 1}}).find("toy.json: widht: unknown key"), std::string::npos);
  EXPECT_NE(error_of({{"width", "wide"}}).find("toy.json: width: expected a number"),
            std::string::npos);
  EXPECT_NE(error_of({{"width", 0}}).find("toy.json: width: must be > 0"), std::string::npos);
  EXPECT_NE(error_of({{"on", 1}}).find("on: expected true or false"), std::string::npos);
  EXPECT_NE(error_of({{"mode", "sometimes"}}).find("mode: must be one of auto, on or off"),
            std::string::npos);
  EXPECT_NE(error_of({{"shape", "oval"}}).find("shape: must be one of round or square"),
            std::string::npos);
  EXPECT_NE(error_of({{"grid", {1, 5}}}).find("grid: must lie in [2, 64]"), std::string::npos);
  EXPECT_NE(error_of({{"grid", 3}}).find("grid: expected [a, b]"), std::string::npos);
  EXPECT_NE(error_of({{"lo", 3}}).find("hi: must be >= lo"), std::string::npos);
  EXPECT_NE(error_of({{"flags", {{"c", true}}}}).find("flags.c: unknown key"), std::string::npos);
  EXPECT_NE(error_of({{"inner", {{"count", 2.5}}}}).find("inner.count: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of({{"inner", {{"count", 10}}}}).find("inner.count: must lie in [1, 9]"),
            std::string::npos);
}

TEST(OptionsSchema, ErrorsInADocumentNameTheLine) {
  const auto path = std::filesystem::temp_directory_path() / "inkflow_options_schema.json";
  std::ofstream(path) << "{\n \"toy\": {\n  \"inner\": {\n   \"count\": 0\n  }\n }\n}\n";
  const JsonDocument doc = read_json_document(path.string());
  try {
    options_from_json<Toy>(doc.value["toy"], OptionsSource(doc, "/toy"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4: toy/inner/count: must lie in [1, 9]"),
              std::string::npos)
        << e.what();
  }
}

TEST(OptionsSchema, ValidatesValuesSetInCode) {
  Toy t;
  EXPECT_NO_THROW(validate_options(t, "toy"));
  t.inner.count = 0;
  EXPECT_THROW(validate_options(t, "toy"), InputError);
  t.inner.count = 3;
  t.mode = "maybe";
  EXPECT_THROW(validate_options(t, "toy"), InputError);
  t.mode = "on";
  t.hi = 0;
  EXPECT_THROW(validate_options(t, "toy"), InputError);
}

TEST(OptionsSchema, DocumentsEveryField) {
  const std::vector<OptionRow> rows = options_table<Toy>("toy.");
  std::vector<std::string> keys;
  for (const auto& r : rows) keys.push_back(r.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"toy.width", "toy.on", "toy.mode", "toy.shape",
                                            "toy.grid", "toy.lo", "toy.hi", "toy.flags.a",
                                            "toy.flags.b", "toy.inner.count"}));
  EXPECT_EQ(rows[0].unit, "px");
  EXPECT_EQ(rows[0].allowed, "> 0");
  EXPECT_EQ(rows[0].default_value, "2.5");
  EXPECT_EQ(rows[2].allowed, "auto, on, off");
  EXPECT_EQ(rows[3].default_value, "\"round\"");
  EXPECT_EQ(rows[6].allowed, "any; must be >= lo");
  const std::string md = markdown_table(rows);
  EXPECT_NE(md.find("| `toy.inner.count` | integer | `3` |  | [1, 9] | how many |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace inkflow
