// The bundled samples' project files read as they are, with the extraction
// section checked against ExtractOptions, and their options round-trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/project.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow {
namespace {

TEST(ProjectSamples, BundledProjectsReadAsTheyAre) {
  int found = 0;
  for (const auto& e : std::filesystem::directory_iterator("samples")) {
    const auto file = e.path() / "project.json";
    if (!std::filesystem::exists(file)) continue;
    ++found;
    const Project p =
        read_project(file.string(), {[](const nlohmann::json& j, const OptionsSource& source) {
                                       ExtractOptions().with_json(j, source);
                                     },
                                     {}});
    EXPECT_TRUE(std::filesystem::exists(p.resolve(p.painting))) << file;
    const ExtractOptions eo = ExtractOptions().with_json(p.extraction, file.string());
    EXPECT_EQ(eo.to_json(), ExtractOptions().with_json(eo.to_json(), "x").to_json());
    EXPECT_FALSE(p.regions.empty() && p.polygons.empty()) << file;
  }
  EXPECT_GE(found, 2);
}

TEST(ProjectSamples, ExtractionOptionsRoundTrip) {
  ExtractOptions o;
  o.masses.max_stroke_width = 33;
  o.fit.t_stroke = 44;
  o.profile.extend_ends = false;
  const ExtractOptions back = ExtractOptions().with_json(o.to_json(), "test");
  EXPECT_EQ(back.to_json(), o.to_json());
  EXPECT_THROW(ExtractOptions().with_json({{"fit", {{"t_stroke", -1.0}}}}, "test"), InputError);
}

}  // namespace
}  // namespace inkflow
