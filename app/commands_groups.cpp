// inkflow groups: the stroke pattern groups (TVCG 2016 Sec. 4.4) of extracted
// strokes in their flow field, as JSON and a picture.
#include <iostream>

#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/stderr_progress.h"
#include "core/animation/group_picture.h"
#include "core/animation/pattern_groups.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/field_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/stroke_io.h"

namespace inkflow::app {

using namespace pipeline;

namespace {

/// The circulating regions the field builder recorded in the EXR's metadata.
std::vector<CirculatingRegion> regions_from_params(const nlohmann::json& params,
                                                   const std::string& source) {
  std::vector<CirculatingRegion> out;
  if (!params.contains("result") || !params["result"].contains("circulating_regions")) return out;
  try {
    for (const auto& r : params["result"]["circulating_regions"]) {
      CirculatingRegion c;
      c.centre = {r.at("centre")[0].get<double>(), r.at("centre")[1].get<double>()};
      c.radius = r.at("radius").get<double>();
      c.spin = r.at("spin").get<int>();
      c.radiant = r.at("radiant").get<bool>();
      c.strokes = r.at("strokes").get<std::vector<int>>();
      out.push_back(c);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("bad circulating_regions metadata: ") + e.what());
  }
  return out;
}

}  // namespace

Command add_groups_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "groups", "Group strokes into stroke pattern groups along the field (JSON + picture)");
  struct Args {
    std::string painting, strokes, field, project, out, png;
    PatternGroupOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("painting", a->painting, "the painting (with --strokes and --field)");
  cmd->add_option("--strokes", a->strokes, "strokes.json from inkflow extract");
  cmd->add_option("--field", a->field, "field.exr from inkflow field");
  cmd->add_option("--project", a->project,
                  "a project instead: the groups inkflow animate moves (the ids transfer takes)");
  cmd->add_option("--t-main", a->o.t_main, "T_main: main-stroke candidates are longer (px, 60)");
  cmd->add_option("--n-stroke", a->o.n_stroke, "N_stroke: grouping mask size (px, 24)");
  cmd->add_option("-o,--output", a->out, "groups.json to write")->required();
  cmd->add_option("--png", a->png, "picture of the groups over the painting");
  return [a]() {
    if (!(a->o.t_main >= 0)) throw InputError("--t-main", "must be >= 0");
    if (!(a->o.n_stroke > 0)) throw InputError("--n-stroke", "must be positive");
    for (const auto& p : {a->out, a->png})
      if (!p.empty()) {
        check_output_path(p);
        check_not_an_input(p, {a->project, a->painting, a->strokes, a->field});
      }
    check_picture_output(a->png);
    if (!a->project.empty()) {
      if (!a->painting.empty() || !a->strokes.empty() || !a->field.empty())
        throw InputError("--project", "give a project or a painting with --strokes and --field");
      check_not_an_input(a->out, {a->project});
      if (!a->png.empty()) check_not_an_input(a->png, {a->project});
      const Project p = read_project_file(a->project);
      StderrProgress progress;
      const auto sc = prepare_animation(p, a->project, std::nullopt, std::nullopt, progress);
      nlohmann::json j = sc->groups.to_json();
      j["params"] = options_to_json(sc->options.groups);
      j["project"] = a->project;
      OutputSet outputs;
      const std::string tmp_json = outputs.add(a->out);
      const std::string tmp_png = a->png.empty() ? "" : outputs.add(a->png);
      write_json_file(tmp_json, j);
      if (!tmp_png.empty())
        write_image(tmp_png, render_group_picture(sc->painting, sc->strokes.strokes, sc->groups,
                                                  sc->field.field));
      outputs.commit();
      std::cout << sc->groups.groups.size() << " stroke pattern groups (ids 0.."
                << static_cast<int>(sc->groups.groups.size()) - 1 << "), "
                << sc->groups.circulating.size() << " circulating groups from "
                << sc->strokes.strokes.size() << " water strokes of " << a->project << " -> "
                << a->out << "\n";
      return 0;
    }
    if (a->painting.empty() || a->strokes.empty() || a->field.empty())
      throw InputError("groups", "give a painting with --strokes and --field, or --project");
    const cv::Mat painting = read_image_bgr(a->painting);
    const StrokeSet set = read_strokes_file(a->strokes);
    check_strokes_fit(set, painting, a->strokes);
    const FieldFile field = read_field_exr(a->field);
    if (!field.field.region.inside_image(painting.cols, painting.rows))
      throw InputError(a->field, "its region lies outside the " + std::to_string(painting.cols) +
                                     "x" + std::to_string(painting.rows) + " painting " +
                                     a->painting + ": the field of another painting?");
    const PatternGroups g =
        group_strokes(set.strokes, field.field, regions_from_params(field.params, a->field), a->o);
    nlohmann::json j = g.to_json();
    j["params"] = options_to_json(a->o);
    j["strokes"] = a->strokes;
    j["field"] = a->field;
    OutputSet outputs;  // both or neither (issue 18)
    write_json_file(outputs.add(a->out), j);
    if (!a->png.empty())
      write_image(outputs.add(a->png), render_group_picture(painting, set.strokes, g, field.field));
    outputs.commit();
    std::cout << g.groups.size() << " stroke pattern groups, " << g.circulating.size()
              << " circulating groups from " << set.strokes.size() << " strokes -> " << a->out
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
