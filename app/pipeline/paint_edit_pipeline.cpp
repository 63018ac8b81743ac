#include "app/pipeline/paint_edit_pipeline.h"

#include <filesystem>

#include "app/pipeline/paint_pipeline.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/progress.h"

namespace inkflow::pipeline {

namespace fs = std::filesystem;

PaintEditInputs paint_edit_inputs(const std::string& config_path, const std::string& image) {
  PaintEditInputs in;
  in.config = read_paint_config(config_path);
  in.image = read_image_bgr(image);
  in.segments = mean_shift_regions(in.image, in.config.globals.segmentation).labels;
  const cv::Mat img = in.image;
  in.render = [img](const PaintConfig& c) {
    NullProgress np;
    const PaintResult r = paint_image(img, c, std::nullopt, np);
    PaintPreview p;
    p.painting = r.painting;
    p.labels = r.regions.labels.labels;
    p.base_count = r.regions.base_count;
    p.overlays = r.regions.overlays;
    return p;
  };
  in.save = [config_path](const PaintConfig& c) {
    nlohmann::json j = c.to_json();
    const fs::path folder = fs::absolute(config_path).parent_path();
    for (auto& r : j["regions"])
      if (r.contains("mask")) {
        const fs::path m = fs::absolute(r["mask"].get<std::string>());
        r["mask"] = m.lexically_relative(folder).string();
      }
    write_json_file(config_path, j, 1);
  };
  return in;
}

}  // namespace inkflow::pipeline
