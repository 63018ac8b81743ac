// inkflow init: a starter project file for a painting, with every parameter of
// every stage at its default (docs/project.md).
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/scan_scale.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/options_schema.h"
#include "core/progress.h"
#include "core/project.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

Command add_init_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("init", "Write a starter project file for a painting");
  struct Args {
    std::string painting, out, obstacles, direction = "1,0", relation = "parallel";
    std::string polygon, water_png, water_polygon;
    std::vector<std::string> regions;
    bool extract = false;
    std::string scale = "auto";
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("painting", a->painting, "the scanned painting")->required();
  cmd->add_option("--region", a->regions, "flow region x,y,w,h (repeatable; default: whole image)")
      ->allow_extra_args(false);
  cmd->add_option("--polygon", a->polygon, "JSON file of flow-region polygons [[x,y],...]");
  cmd->add_option("--obstacles", a->obstacles, "obstacle mask PNG (non-zero = obstacle)");
  cmd->add_option("--water-png", a->water_png,
                  "PNG of the water found in the regions (white = water), to check");
  cmd->add_option("--water-polygon", a->water_polygon,
                  "JSON file of polygons that are the water (overrides the estimate)");
  cmd->add_option("--direction", a->direction, "global flow direction dx,dy (default 1,0)");
  cmd->add_option("--relation", a->relation, "strokes run parallel or perpendicular to the flow");
  cmd->add_flag("--extract", a->extract,
                "extract the strokes now and cache them beside the project (<name>.strokes.json)");
  cmd->add_option("--scale", a->scale,
                  "the scan's resolution against the one the lengths suit (about 2400 px across a "
                  "scroll section), or auto: the one of 1, 1.5, 2, 3 at which the water's line "
                  "strokes are found (default auto); written as extraction.scale");
  cmd->add_option("-o,--output", a->out, "project.json to write")->required();
  return [a]() {
    const bool auto_scale = a->scale == "auto";
    double scale = 1;
    if (!auto_scale) {
      std::size_t used = 0;
      try {
        scale = std::stod(a->scale, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != a->scale.size() || !std::isfinite(scale))
        throw InputError("--scale", "must be a number or auto, not '" + a->scale + "'");
      if (!(scale >= 0.1 && scale <= 20)) throw InputError("--scale", "must lie in [0.1, 20]");
    }
    check_output_path(a->out);
    // Never over an input (issue 18): the painting, the mask, the polygon files.
    const std::vector<std::string> inputs{a->painting, a->obstacles, a->polygon, a->water_polygon};
    check_not_an_input(a->out, inputs);
    const cv::Mat painting = read_image_bgr(a->painting);
    Project p;
    p.file = a->out;
    const fs::path base = fs::absolute(a->out).parent_path();
    auto relative = [&](const std::string& path) {
      return fs::relative(fs::absolute(path), base).generic_string();
    };
    p.painting = relative(a->painting);
    FlowRegions regions;
    regions.rects = parse_regions(a->regions);
    if (!a->polygon.empty()) regions.polygons = read_polygons_file(a->polygon);
    validate_regions(regions, painting.cols, painting.rows, "--region",
                     a->polygon.empty() ? "--polygon" : a->polygon);
    p.regions = regions.rects;
    p.polygons = regions.polygons;
    if (!a->water_polygon.empty()) {
      p.water_polygons = read_polygons_file(a->water_polygon);
      const FlowRegions w{{}, p.water_polygons};
      validate_regions(w, painting.cols, painting.rows, a->water_polygon, a->water_polygon);
    }
    if (!a->water_png.empty()) {
      check_output_path(a->water_png);
      check_not_an_input(a->water_png,
                         {a->painting, a->obstacles, a->polygon, a->water_polygon, a->out});
    }
    if (!a->obstacles.empty()) {
      const cv::Mat mask = read_image_gray(a->obstacles);
      check_same_size(mask, painting, a->obstacles);
      p.obstacle_mask = relative(a->obstacles);
    }
    p.field.direction = parse_direction(a->direction);
    p.field.relation = parse_relation(a->relation, "--relation");
    ExtractOptions eo;
    eo.scale = scale;
    StderrProgress progress;
    std::optional<StrokeWater> found;
    if (auto_scale) {
      // A finer or coarser scan than the lengths suit: the scale at which the
      // water's line strokes are found (choose_scan_scale).
      pipeline::ScanScaleChoice c =
          pipeline::choose_scan_scale(p, a->out, painting, regions, eo, progress);
      eo.scale = c.scale;
      found = std::move(c.result);
      if (c.scale != 1)
        std::cout << "scale " << c.scale << " chosen: the water strokes cover "
                  << static_cast<long long>(std::llround(c.area)) << " px^2 there, "
                  << static_cast<long long>(std::llround(c.stroke_area.front()))
                  << " at scale 1 (the scan is " << (c.scale > 1 ? "finer" : "coarser")
                  << " than the lengths suit; --scale 1 keeps them)"
                  << "\n";
    }
    p.extraction = eo.to_json();
    p.animation = AnimationOptions();
    p.scene_options = options_to_json(SceneOptions());
    // The strokes and the water, found now to report them (and cached with --extract).
    const StrokeWater w =
        found ? std::move(*found) : strokes_and_water(p, a->out, painting, regions, eo, progress);
    if (!a->water_png.empty()) write_image(a->water_png, w.water);
    if (a->extract) {
      const std::string strokes =
          (fs::path(a->out).parent_path() / (fs::path(a->out).stem().string() + ".strokes.json"))
              .string();
      check_output_path(strokes);
      check_not_an_input(strokes, inputs);
      StrokeSet set = w.strokes;
      set.painting = a->painting;
      write_strokes_file(strokes, set);
      p.strokes = relative(strokes);
    }
    write_project(a->out, p);
    std::cout << "wrote project " << a->out << " for " << a->painting << " ("
              << (p.regions.empty() ? std::string("whole image")
                                    : std::to_string(p.regions.size()) + " region(s)")
              << (p.strokes.empty() ? "" : ", strokes cached in " + p.strokes)
              << "): " << w.water_strokes << " water strokes of " << w.strokes.strokes.size()
              << "\n";
    if (const std::string still = still_reasons_line(w.still_reasons); !still.empty())
      std::cout << still << "\n";
    if (const double gain = w.strokes.params.value("/density/gain_used"_json_pointer, 1.0);
        gain > 1.001) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "the scan's darkest ink is pale (density %.3f, under %g: flat levels or "
                    "faded ink): its ink density is raised %.2f times "
                    "(extraction.density.contrast_reference 0 keeps it as scanned)",
                    w.strokes.params.value("/density/darkest_ink"_json_pointer, 0.0),
                    eo.density.contrast_reference, gain);
      std::cout << line << "\n";
    }
    if (const std::string note = direction_note(p.field.direction, w.water_direction);
        !note.empty())
      std::cout << note << "\n";
    if (w.water_strokes == 0)
      std::cout << no_water_strokes_line(painting, w.water, w.ink, p.field.direction,
                                         w.water_direction, w.lines,
                                         p.field.relation == StrokeRelation::kPerpendicular,
                                         scaled_lengths(p.animation.texture, eo.scale),
                                         eo.water.min_direction_correction, w.painted)
                << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
