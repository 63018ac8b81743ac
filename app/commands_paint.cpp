// inkflow paint: a photo or a painting painted with region-wise fields and
// curved textured brush strokes (issue 15); --init writes a starter config
// and a picture of the regions with their ids.
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/paint_pipeline.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field/field_picture.h"
#include "core/image_io.h"
#include "core/json_io.h"

namespace inkflow::app {

using namespace pipeline;

Command add_paint_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "paint",
      "Paint an image with region-wise fluid, vortex, RBF and hybrid fields and brush "
      "strokes (--init: a starter paint.json)");
  struct Args {
    std::string image, config, out, regions, size, field_png;
    bool init = false;
    std::optional<std::uint64_t> seed;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("image", a->image, "the photo or painting")->required();
  cmd->add_flag("--init", a->init, "write a starter paint.json (-o) with mean-shift regions");
  cmd->add_option("-c,--config", a->config, "paint.json");
  cmd->add_option("-o,--output", a->out, "the painting (PNG), or with --init the paint.json")
      ->required();
  cmd->add_option("--seed", a->seed, "seed of every random choice (default: the config's)");
  cmd->add_option("--size", a->size, "output WxH (the image is scaled to it first)");
  cmd->add_option("--regions", a->regions, "a picture of the regions with their ids");
  cmd->add_option("--field-png", a->field_png, "a LIC picture of the regions' fields");
  return [a]() {
    std::vector<std::string> inputs{a->image, a->config};
    check_not_an_input(a->out, inputs);
    if (!a->regions.empty()) check_not_an_input(a->regions, inputs);
    if (!a->field_png.empty()) check_not_an_input(a->field_png, inputs);
    cv::Mat image = read_image_bgr(a->image);
    if (!a->size.empty()) {
      const cv::Size s = parse_size(a->size, "--size");
      cv::resize(image, image, s, 0, 0, cv::INTER_AREA);
    }
    OutputSet outputs;
    const std::string tmp_out = outputs.add(a->out);
    const std::string tmp_regions = a->regions.empty() ? "" : outputs.add(a->regions);
    const std::string tmp_field = a->field_png.empty() ? "" : outputs.add(a->field_png);
    if (a->init && !tmp_field.empty())
      throw InputError("--field-png", "draws a painting's fields: not with --init");
    if (a->init) {
      if (!a->config.empty()) throw InputError("--init", "writes a config: give no -c");
      const StarterConfig s = starter_paint_config(image);
      write_json_file(tmp_out, s.config);
      if (!tmp_regions.empty()) write_image(tmp_regions, region_picture(image, s.labels));
      outputs.commit();
      std::cout << "paint --init: " << s.labels.count << " regions (ids 0.." << s.labels.count - 1
                << ") -> " << a->out << "\n";
      return 0;
    }
    if (a->config.empty()) throw InputError("paint", "give the paint config with -c paint.json");
    const PaintConfig config = read_paint_config(a->config);
    StderrProgress progress;
    const PaintResult r = paint_image(image, config, a->seed, progress);
    // The config in force beside the painting.
    const std::string record = a->out + ".json";
    const std::string tmp_record = outputs.add(record);
    nlohmann::json rec = config.to_json();
    if (a->seed) rec["seed"] = *a->seed;
    rec["image"] = a->image;
    rec["strokes"] = r.strokes.size();
    write_json_file(tmp_record, rec);
    write_image(tmp_out, r.painting);
    if (!tmp_regions.empty()) write_image(tmp_regions, region_picture(image, r.regions.labels));
    if (!tmp_field.empty())
      write_image(tmp_field,
                  render_field_picture(image, combined_field(r, image.size(), config.globals.cell),
                                       {}, {}, {}));
    outputs.commit();
    std::cout << "paint: " << r.regions.labels.count << " regions, " << r.strokes.size()
              << " strokes, " << image.cols << "x" << image.rows << " -> " << a->out << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
