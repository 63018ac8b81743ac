// The tables of every stage parameter in docs/project.md are the options'
// schemas (issue 12): the test fails when the doc and the schema differ.
// INKFLOW_UPDATE_DOCS=1 rewrites them from the schemas.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/pipeline/animation_pipeline.h"
#include "core/animation/animation_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/options_schema.h"
#include "core/painterly/paint_config.h"
#include "core/transfer/group_fill.h"
#include "core/transfer/group_transfer.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/scene_builder.h"

namespace inkflow {
namespace {

std::vector<OptionRow> field_rows() {
  std::vector<OptionRow> out;
  for (const auto& r : options_table<FieldOptions>("field."))
    if (r.key != "field.direction" && r.key != "field.relation") out.push_back(r);  // top level
  return out;
}

/// Checks (or, with INKFLOW_UPDATE_DOCS, rewrites) the marked tables of a doc.
void check_tables(const std::string& file,
                  const std::vector<std::pair<std::string, std::vector<OptionRow>>>& sections) {
  const std::string path = std::string(INKFLOW_SOURCE_DIR) + "/docs/" + file;
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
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
    EXPECT_EQ(have, want) << "docs/" << file << "'s " << name
                          << " table differs from the schema (INKFLOW_UPDATE_DOCS=1 rewrites it)";
    EXPECT_GT(rows.size(), 3u);
  }
  if (update) write_atomically(path, [&](const std::string& tmp) { std::ofstream(tmp) << doc; });
}

TEST(OptionsDoc, ProjectMdTablesAreTheSchemas) {
  check_tables("project.md",
               {{"extraction", options_table<ExtractOptions>("extraction.")},
                {"field", field_rows()},
                {"animation", options_table<AnimationOptions>("animation.")},
                {"scene", options_table<SceneOptions>("scene.options.")},
                {"transfer", options_table<GroupTransferOptions>("transfer.options.")},
                {"transfer_fill", options_table<GroupFillOptions>("transfer.fill_options.")}});
}

TEST(OptionsDoc, PaintMdTablesAreTheSchemas) {
  check_tables("paint.md", {{"paint", options_table<PaintGlobals>("")},
                            {"paint_region", options_table<RegionPaint>("default.")}});
}

TEST(ProjectFile, SceneOptionsAreReadAndChecked) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "inkflow_scene_options";
  fs::create_directories(dir);
  const std::string file = (dir / "p.json").string();
  std::ofstream(file) << "{\n \"inkflow_project\": 1,\n \"painting\": \"a.png\",\n \"scene\": {\n"
                         "  \"options\": {\"idw_power\": 3, \"mesh\": {\"max_edge\": 12}}\n }\n}\n";
  const Project p = pipeline::read_project_file(file);
  const SceneOptions so = pipeline::project_scene_options(p, file);
  EXPECT_EQ(so.idw_power, 3);
  EXPECT_EQ(so.mesh.max_edge, 12);
  EXPECT_EQ(so.units_per_pixel, SceneOptions().units_per_pixel);
  std::ofstream(file) << "{\n \"inkflow_project\": 1,\n \"painting\": \"a.png\",\n \"scene\": {\n"
                         "  \"options\": {\"idw_power\": -1}\n }\n}\n";
  try {
    pipeline::read_project_file(file);
    FAIL() << "a negative idw_power was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 5: scene/options/idw_power: must be > 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace inkflow
