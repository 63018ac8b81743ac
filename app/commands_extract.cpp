// inkflow extract: the strokes that draw the water, as two-level skeletal strokes.
#include <cmath>
#include <fstream>
#include <iostream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/extraction_cache.h"
#include "app/pipeline/input_checks.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/initial_field.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/options_schema.h"
#include "core/progress.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/stroke_overlay.h"

namespace inkflow::app {

using namespace pipeline;

Command add_extract_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("extract", "Extract the water strokes of a painting as skeletal strokes");
  struct Args {
    std::string painting, out, overlay, svg, polygon, water_png, water_polygon;
    std::string direction = "1,0", relation = "parallel";
    std::vector<std::string> regions;
    ExtractOptions o;
    double overlay_scale = 1.0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("painting", a->painting, "scanned painting (PNG, JPEG, TIFF, ...)")->required();
  cmd->add_option("-o,--output", a->out, "strokes.json to write")->required();
  cmd->add_option("--region", a->regions,
                  "flow region x,y,w,h in pixels (repeatable; default: whole image)")
      ->allow_extra_args(false);
  cmd->add_option("--polygon", a->polygon, "JSON file of flow-region polygons [[x,y],...]");
  cmd->add_option("--t-stroke", a->o.fit.t_stroke,
                  "T_stroke: strokes shorter than this get a straight flow path (px, default 60)");
  cmd->add_option("--max-stroke-width", a->o.masses.max_stroke_width,
                  "ink thicker than this is a mass/obstacle (px, default 20)");
  cmd->add_option("--min-length", a->o.min_stroke_length,
                  "drop strokes shorter than this (px, default 8)");
  cmd->add_option("--low", a->o.segmentation.low, "ink grow threshold (0 = automatic)");
  cmd->add_option("--high", a->o.segmentation.high, "ink seed threshold (0 = automatic)");
  cmd->add_option("--max-megapixels", a->o.max_megapixels,
                  "largest area analysed at once, Mpx (about 90 bytes a pixel; default 30)");
  cmd->add_option("--scale", a->o.scale,
                  "the scan's resolution against the one the lengths suit (about 2400 px across a "
                  "scroll section): every length is multiplied by it (default 1)");
  cmd->add_option("--png", a->overlay,
                  "also write a picture: skeletons, flow paths and obstacles over the painting");
  cmd->add_option("--png-scale", a->overlay_scale,
                  "size of the picture relative to the painting (default 1)");
  cmd->add_option("--svg", a->svg, "SVG of skeletons, flow paths and obstacles");
  cmd->add_option("--direction", a->direction,
                  "global flow direction dx,dy, for telling the water's strokes (default 1,0)");
  cmd->add_option("--relation", a->relation, "strokes run parallel or perpendicular to the flow");
  cmd->add_option("--water-png", a->water_png,
                  "PNG of the water found in the regions (white = water), to check");
  cmd->add_option("--water-polygon", a->water_polygon,
                  "JSON file of polygons that are the water (overrides the estimate)");
  return [a]() {
    auto positive = [](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw InputError(name, "must be a positive number");
    };
    positive(a->o.fit.t_stroke, "--t-stroke");
    positive(a->o.masses.max_stroke_width, "--max-stroke-width");
    positive(a->overlay_scale, "--png-scale");
    if (a->overlay_scale > 8) throw InputError("--png-scale", "must be at most 8");
    if (!(a->o.min_stroke_length >= 0)) throw InputError("--min-length", "must be >= 0");
    if (!(a->o.max_megapixels >= 0.01 && a->o.max_megapixels <= 10000))
      throw InputError("--max-megapixels", "must lie in [0.01, 10000]");
    if (!(a->o.scale >= 0.1 && a->o.scale <= 20))
      throw InputError("--scale", "must lie in [0.1, 20]");
    if (!(a->o.segmentation.low >= 0 && a->o.segmentation.low < 1))
      throw InputError("--low", "must lie in [0, 1)");
    if (!(a->o.segmentation.high >= 0 && a->o.segmentation.high < 1))
      throw InputError("--high", "must lie in [0, 1)");
    FlowRegions regions;
    regions.rects = parse_regions(a->regions);
    if (!a->polygon.empty()) regions.polygons = read_polygons_file(a->polygon);
    const Vec2 direction = parse_direction(a->direction);
    const bool across = parse_relation(a->relation, "--relation") == StrokeRelation::kPerpendicular;
    std::vector<Polyline> water_polygons;
    if (!a->water_polygon.empty()) water_polygons = read_polygons_file(a->water_polygon);
    for (const auto& p : {a->out, a->overlay, a->svg, a->water_png})
      if (!p.empty()) {
        check_output_path(p);
        check_not_an_input(p, {a->painting, a->polygon, a->water_polygon});
      }
    check_picture_output(a->overlay);
    check_picture_output(a->water_png);
    const cv::Mat painting = read_image_bgr(a->painting);
    validate_regions(regions, painting.cols, painting.rows, "--region",
                     a->polygon.empty() ? "--polygon" : a->polygon);
    check_extraction_size(painting.size(), regions, a->o, a->painting);
    StderrProgress progress;
    cv::Mat drawn;
    if (!water_polygons.empty()) {
      const FlowRegions w{{}, water_polygons};
      validate_regions(w, painting.cols, painting.rows, a->water_polygon, a->water_polygon);
      drawn = region_mask(w, painting.cols, painting.rows);
    }
    StrokeSet set = cached_extract_strokes(painting, regions, a->o, &progress);
    set.painting = a->painting;
    const WaterIdentification id =
        identify_water_strokes(painting, region_mask(regions, painting.cols, painting.rows), set,
                               direction, across, a->o.effective().water, drawn);
    // All outputs or none (issue 18): each to a temporary, renamed together.
    OutputSet outputs;
    if (!a->water_png.empty()) write_image(outputs.add(a->water_png), id.water);
    write_strokes_file(outputs.add(a->out), set);
    if (!a->overlay.empty()) {
      OverlayOptions oo;
      oo.scale = a->overlay_scale;
      write_image(outputs.add(a->overlay), render_stroke_overlay(painting, set, oo));
    }
    if (!a->svg.empty()) {
      const std::string svg = render_stroke_svg(set);
      write_bytes_checked(outputs.add(a->svg), svg, a->svg);
    }
    outputs.commit();
    std::cout << "extracted " << set.strokes.size() << " strokes (" << id.water_strokes
              << " water, " << set.strokes.size() - id.water_strokes << " still) and "
              << set.obstacles.size() << " obstacle candidates from " << a->painting << " -> "
              << a->out << "\n";
    if (const std::string still = still_reasons_line(still_reasons(id)); !still.empty())
      std::cout << still << "\n";
    if (const std::string note = direction_note(direction, id.direction); !note.empty())
      std::cout << note << "\n";
    if (id.water_strokes == 0)
      std::cout << no_water_strokes_line(painting, id.water, id.ink, direction, id.direction,
                                         id.lines, across,
                                         scaled_lengths(TextureFlowOptions(), a->o.scale),
                                         a->o.water.min_direction_correction, id.painted)
                << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
