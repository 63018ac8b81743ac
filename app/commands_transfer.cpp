// inkflow transfer: stroke pattern groups of a painting with painted water
// carried onto another painting and blended in (TVCG 2016 Sec. 6.2), written
// as a project for the target that animate, scene, view and web run.
#include <iostream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/transfer_pipeline.h"
#include "app/stderr_progress.h"
#include "core/error.h"

namespace inkflow::app {

using namespace pipeline;

Command add_transfer_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "transfer",
      "Carry stroke pattern groups onto another painting (Poisson blended) and write its project");
  struct Args {
    std::string from, to, fill, out, composite, direction;
    std::vector<std::string> groups, places;
    TransferRequest rq;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--from", a->from, "the source project (a painting whose water is painted)")
      ->required();
  cmd->add_option("--groups", a->groups,
                  "group ids ID[,ID...] (repeatable; the ids of inkflow groups --project)")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--to", a->to, "the target painting")->required();
  cmd->add_option("--place", a->places,
                  "x,y[,scale[,angle]]: the groups' centre lands at x,y (target pixels), scaled, "
                  "turned clockwise by angle degrees (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--fill", a->fill,
                  "JSON polygon of the target's water [[x,y],...]: tile the groups over it");
  cmd->add_option("--direction", a->direction,
                  "the target's flow dx,dy (default: the source's, turned by the first --place)");
  cmd->add_option("--seed", a->rq.fill_options.seed, "seed of --fill's random choices (1)");
  cmd->add_option("--scale-jitter", a->rq.fill_options.scale_jitter,
                  "--fill scales within 1 +- this (0.15)");
  cmd->add_flag("--mixed-gradients", a->rq.options.blend.mixed_gradients,
                "guide the blend by the stronger of the source's and target's gradients");
  cmd->add_option("-o,--output", a->out, "the target's project.json to write")->required();
  cmd->add_option("--composite", a->composite,
                  "the composite painting to write (default: <output>_painting.png)");
  return [a]() {
    TransferRequest rq = a->rq;
    rq.from = a->from;
    rq.to = a->to;
    rq.fill = a->fill;
    rq.out = a->out;
    rq.composite = a->composite;
    rq.groups = parse_ids(a->groups, "--groups");
    for (const auto& t : a->places) {
      const PlaceArg p = parse_place(t);
      rq.places.push_back({p.at, p.scale, p.angle_deg, t});
    }
    if (!a->direction.empty()) rq.direction = parse_direction(a->direction);
    StderrProgress progress;
    const TransferSummary s = run_transfer(rq, progress);
    std::cout << s.placements << " placements, " << s.strokes << " strokes -> " << rq.out
              << " (painting " << s.composite << ", strokes " << s.strokes_file << "); ink covers "
              << s.coverage * 100 << "% of the region (source water " << s.source_density * 100
              << "%)\n";
    return 0;
  };
}

}  // namespace inkflow::app
