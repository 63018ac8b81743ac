// inkflow synth: a synthetic ink painting of water with its ground truth.
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/geometry.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/synth/synthetic_painting.h"

namespace inkflow::app {

namespace {

/// The generator's options are checked by their schema, which names them by
/// key; the command names its flags.
void check_flags(const SynthOptions& o) {
  static const std::map<std::string, std::string> flag = {{"width", "--size"},
                                                          {"height", "--size"},
                                                          {"strokes", "--strokes"},
                                                          {"rocks", "--rocks"},
                                                          {"max_stroke_width", "--max-width"},
                                                          {"faded", "--faded"},
                                                          {"stains", "--stains"},
                                                          {"uneven_lighting", "--lighting"},
                                                          {"bleeding", "--bleeding"},
                                                          {"jpeg_quality", "--jpeg"},
                                                          {"dry_brush", "--dry-brush"}};
  try {
    validate_options(o, "synth");
  } catch (const InputError& e) {
    const std::string key = e.input().substr(std::string("synth: ").size());
    const std::string problem = std::string(e.what()).substr(e.input().size() + 2);
    const auto f = flag.find(key);
    throw InputError(f != flag.end() ? f->second : key, problem);
  }
}

}  // namespace

Command add_synth_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("synth", "Paint a synthetic ink painting of water with ground truth");
  struct Args {
    SynthOptions o;
    std::string preset = "clean";
    std::string size = "640x480";
    std::string out, truth, mask;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("-o,--output", a->out, "painting PNG to write")->required();
  cmd->add_option("--truth", a->truth, "truth JSON to write (default: <output>.truth.json)");
  cmd->add_option("--mask", a->mask,
                  "obstacle mask PNG to write (default: <output>.obstacles.png)");
  cmd->add_option("--preset", a->preset, "clean | dense-aged (sets the knobs below first)")
      ->check(CLI::IsMember({"clean", "dense-aged"}));
  cmd->add_option("--size", a->size, "WxH in pixels (default 640x480)");
  cmd->add_option("--seed", a->o.seed, "random seed (default 1)");
  cmd->add_option("--strokes", a->o.strokes, "target number of strokes");
  cmd->add_flag("--dense,!--sparse", a->o.dense, "let strokes touch and cross");
  cmd->add_option("--rocks", a->o.rocks, "rocks in the stream, 0..4");
  cmd->add_flag("--bank,!--no-bank", a->o.bank, "a dark bank along one edge");
  cmd->add_flag("--whirl,!--no-whirl", a->o.whirl, "a whirl with Chiu-je strokes");
  cmd->add_option("--max-width", a->o.max_stroke_width, "widest brush, pixels");
  cmd->add_option("--faded", a->o.faded, "0..1 faded ink");
  cmd->add_option("--stains", a->o.stains, "number of water stains");
  cmd->add_option("--lighting", a->o.uneven_lighting, "0..1 uneven scan lighting");
  cmd->add_option("--bleeding", a->o.bleeding, "ink bleeding sigma, pixels");
  cmd->add_option("--jpeg", a->o.jpeg_quality, "JPEG quality of a round trip (0 = none)");
  cmd->add_option("--dry-brush", a->o.dry_brush, "fraction of dry-brush strokes");
  return [a, cmd]() {
    SynthOptions o = a->o;
    if (a->preset == "dense-aged") {
      // The preset sets the ageing knobs; explicitly given options still win.
      SynthOptions p = SynthOptions::dense_aged(o.seed);
      auto given = [&](const char* name) { return cmd->count(name) > 0; };
      if (!given("--strokes")) o.strokes = p.strokes;
      if (!given("--dense")) o.dense = p.dense;
      if (!given("--faded")) o.faded = p.faded;
      if (!given("--stains")) o.stains = p.stains;
      if (!given("--lighting")) o.uneven_lighting = p.uneven_lighting;
      if (!given("--bleeding")) o.bleeding = p.bleeding;
      if (!given("--jpeg")) o.jpeg_quality = p.jpeg_quality;
      if (!given("--dry-brush")) o.dry_brush = p.dry_brush;
    }
    int w = 0, h = 0;
    char x = 0;
    std::istringstream in(a->size);
    if (!(in >> w >> x >> h) || x != 'x' || !in.eof())
      throw InputError("--size", "expected WxH, got '" + a->size + "'");
    o.width = w;
    o.height = h;
    check_flags(o);
    const std::string truth = a->truth.empty() ? a->out + ".truth.json" : a->truth;
    const std::string mask = a->mask.empty() ? a->out + ".obstacles.png" : a->mask;
    for (const auto& p : {a->out, truth, mask}) check_output_path(p);
    const SynthPainting painting = generate_synthetic_painting(o);
    nlohmann::json tj = painting.truth.to_json();
    tj["painting"] = std::filesystem::path(a->out).filename().string();
    tj["obstacle_mask"] = std::filesystem::path(mask).filename().string();
    write_image(a->out, painting.image);
    write_image(mask, painting.obstacle_mask);
    write_json_file(truth, tj, -1);
    std::cout << "wrote " << a->out << " (" << o.width << "x" << o.height << ", "
              << painting.truth.strokes.size() << " strokes), " << truth << ", " << mask << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
