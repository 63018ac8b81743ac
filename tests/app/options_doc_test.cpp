// The tables of every stage parameter in docs/project.md are the options'
// schemas (issue 12): the test fails when the doc and the schema differ.
// INKFLOW_UPDATE_DOCS=1 rewrites them from the schemas.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/animation/animation_options.h"
#include "core/atomic_file.h"
#include "core/field/build_field.h"
#include "core/options_schema.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow {
namespace {

std::vector<OptionRow> field_rows() {
  std::vector<OptionRow> out;
  for (const auto& r : options_table<FieldOptions>("field."))
    if (r.key != "field.direction" && r.key != "field.relation") out.push_back(r);  // top level
  return out;
}

TEST(OptionsDoc, ProjectMdTablesAreTheSchemas) {
  const std::string path = std::string(INKFLOW_SOURCE_DIR) + "/docs/project.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::vector<std::pair<std::string, std::vector<OptionRow>>> sections = {
      {"extraction", options_table<ExtractOptions>("extraction.")},
      {"field", field_rows()},
      {"animation", options_table<AnimationOptions>("animation.")}};
  const bool update = std::getenv("INKFLOW_UPDATE_DOCS") != nullptr;
  for (const auto& [name, rows] : sections) {
    const std::string open = "<!-- options:" + name + " -->\n", close = "<!-- /options -->";
    const auto a = doc.find(open);
    ASSERT_NE(a, std::string::npos) << path << " lacks " << open;
    const auto b = doc.find(close, a);
    ASSERT_NE(b, std::string::npos) << path << ": " << open << " is not closed";
    const std::string want = markdown_table(rows);
    const std::string have = doc.substr(a + open.size(), b - a - open.size());
    if (update) {
      doc.replace(a + open.size(), b - a - open.size(), want);
      continue;
    }
    EXPECT_EQ(have, want) << "docs/project.md's " << name
                          << " table differs from the schema (INKFLOW_UPDATE_DOCS=1 rewrites it)";
    EXPECT_GT(rows.size(), 10u);
  }
  if (update) write_atomically(path, [&](const std::string& tmp) { std::ofstream(tmp) << doc; });
}

}  // namespace
}  // namespace inkflow
