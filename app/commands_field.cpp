// inkflow field: the artistic flow field of a painting's water (TVCG 2016
// Sec. 4.3–5.3) as a float EXR, with an LIC picture.
#include <cmath>
#include <iostream>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <optional>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/input_checks.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/build_field.h"
#include "core/field/field_io.h"
#include "core/field/field_picture.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow::app {

using namespace pipeline;

Command add_field_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "field", "Build the flow field of the water from extracted strokes (EXR + LIC picture)");
  struct Args {
    std::string painting, strokes, obstacles, out, png, scribble, region, polygon;
    std::vector<std::string> regions;
    std::string direction = "1,0", relation = "parallel", grid = "256x256",
                smooth = "tensor,laplacian", whirls = "auto";
    double png_scale = 1.0;
    FieldOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("painting", a->painting, "the painting the strokes came from")->required();
  cmd->add_option("--region", a->regions,
                  "flow region x,y,w,h in pixels (repeatable; the field covers the regions' and "
                  "polygons' bounding box)")
      ->allow_extra_args(false);
  cmd->add_option("--polygon", a->polygon, "JSON file of flow-region polygons [[x,y],...]");
  cmd->add_option("--strokes", a->strokes, "strokes.json from inkflow extract")->required();
  cmd->add_option("--obstacles", a->obstacles,
                  "obstacle mask PNG (non-zero = obstacle; default: the strokes' ink masses)");
  cmd->add_option("--direction", a->direction, "global flow direction dx,dy (default 1,0)");
  cmd->add_option("--relation", a->relation, "strokes run parallel or perpendicular to the flow");
  cmd->add_option("--grid", a->grid, "grid cells NXxNY (default 256x256)");
  cmd->add_option("--smooth", a->smooth, "smoothers: tensor,laplacian | tensor | laplacian | none");
  cmd->add_option("--whirls", a->whirls, "auto (detect and synthesise) or none");
  cmd->add_option("--scribble", a->scribble,
                  "JSON {\"scribbles\":[{\"path\":[[x,y],...],\"speed\":s,\"radius\":r}]}");
  cmd->add_option("--max-steps", a->o.max_steps, "Navier–Stokes steps at most (default 400)");
  cmd->add_option("--strength", a->o.initial.strength_scale,
                  "S_field: mean speed in painting pixels per frame (default 1)");
  cmd->add_option("--vorticity", a->o.fluid.vorticity_epsilon,
                  "vorticity confinement epsilon (default 0.3)");
  cmd->add_option("-o,--output", a->out, "field.exr to write")->required();
  cmd->add_option("--png", a->png, "LIC picture of the field over the painting");
  cmd->add_option("--png-scale", a->png_scale, "size of the picture relative to the region");
  return [a]() {
    FieldOptions& o = a->o;
    if (a->regions.empty() && a->polygon.empty())
      throw InputError("field", "give the flow region as --region x,y,w,h and/or --polygon FILE");
    std::optional<Rect> region;
    FlowRegions flow;
    flow.rects = parse_regions(a->regions);
    if (!a->polygon.empty()) flow.polygons = read_polygons_file(a->polygon);
    o.direction = parse_direction(a->direction);
    o.relation = parse_relation(a->relation, "--relation");
    {
      int gx = 0, gy = 0;
      char x = 0, extra = 0;
      std::istringstream s(a->grid);
      if (!(s >> gx >> x >> gy) || (x != 'x' && x != 'X') || (s >> extra))
        throw InputError("--grid " + a->grid, "expected NXxNY, e.g. 256x256");
      o.nx = gx, o.ny = gy;
      validate_options(o, "--grid " + a->grid);  // the range is FieldOptions' schema
    }
    o.tensor_smoothing = o.laplacian_smoothing = false;
    {
      std::stringstream s(a->smooth);
      std::string item;
      while (std::getline(s, item, ',')) {
        if (item == "tensor")
          o.tensor_smoothing = true;
        else if (item == "laplacian")
          o.laplacian_smoothing = true;
        else if (item != "none")
          throw InputError("--smooth " + a->smooth, "items must be tensor, laplacian or none");
      }
    }
    if (a->whirls != "auto" && a->whirls != "none")
      throw InputError("--whirls " + a->whirls, "must be auto or none");
    o.whirls = a->whirls == "auto";
    if (o.max_steps < 0) throw InputError("--max-steps", "must be >= 0");
    if (!(o.initial.strength_scale > 0) || !std::isfinite(o.initial.strength_scale))
      throw InputError("--strength", "must be a positive number");
    if (!(o.fluid.vorticity_epsilon >= 0)) throw InputError("--vorticity", "must be >= 0");
    if (!(a->png_scale > 0 && a->png_scale <= 8))
      throw InputError("--png-scale", "must lie in (0, 8]");
    for (const auto& p : {a->out, a->png})
      if (!p.empty()) {
        check_output_path(p);
        check_not_an_input(p, {a->painting, a->strokes, a->obstacles, a->scribble, a->polygon});
      }
    if (a->out == a->png) throw InputError(a->out, "is both -o and --png; give two paths");
    check_picture_output(a->png);
    const cv::Mat painting = read_image_bgr(a->painting);
    validate_regions(flow, painting.cols, painting.rows, "--region",
                     a->polygon.empty() ? "--polygon" : a->polygon);
    {
      const cv::Rect b = cv::boundingRect(region_mask(flow, painting.cols, painting.rows));
      region = Rect{b.x, b.y, b.width, b.height};
      a->region = std::to_string(b.x) + "," + std::to_string(b.y) + "," + std::to_string(b.width) +
                  "," + std::to_string(b.height);
    }
    if (region->empty() || !region->inside_image(painting.cols, painting.rows))
      throw InputError("--region " + a->region, "is empty or off the " +
                                                    std::to_string(painting.cols) + "x" +
                                                    std::to_string(painting.rows) + " painting");
    StrokeSet strokes = read_strokes_file(a->strokes);
    check_strokes_fit(strokes, painting, a->strokes);
    // Only the water's strokes shape the flow (strokes.json's water flags).
    std::erase_if(strokes.strokes, [](const SkeletalStroke& s) { return !s.water; });
    cv::Mat mask;
    if (!a->obstacles.empty()) {
      mask = read_image_gray(a->obstacles);
      check_same_size(mask, painting, a->obstacles);
    } else {
      mask = obstacle_mask_from_strokes(strokes);
    }
    std::vector<Scribble> scribbles;
    if (!a->scribble.empty())
      scribbles = read_scribbles_file(a->scribble, painting.cols, painting.rows);
    StderrProgress progress;
    const FieldResult r = build_field(strokes, *region, mask, scribbles, o, progress);
    nlohmann::json params = {{"painting", a->painting},
                             {"strokes", a->strokes},
                             {"obstacles", a->obstacles},
                             {"region", {region->x, region->y, region->width, region->height}},
                             {"options", o.to_json()},
                             {"result", r.to_json()}};
    OutputSet outputs;  // both or neither (issue 18)
    write_field_exr(outputs.add(a->out), r.field, params);
    if (!a->png.empty()) {
      FieldPictureOptions po;
      po.scale = a->png_scale;
      write_image(outputs.add(a->png),
                  render_field_picture(painting, r.field, r.solid, r.singularities, r.regions, po));
    }
    outputs.commit();
    std::cout << "field " << o.nx << "x" << o.ny << " over " << a->region << ": "
              << r.regions.size() << " circulating regions, " << r.singularities.size()
              << " singular points, " << r.fluid_steps << " Navier-Stokes steps -> " << a->out
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
