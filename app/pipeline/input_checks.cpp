#include "app/pipeline/input_checks.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow::pipeline {

namespace {
std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}
}  // namespace

void check_same_size(const cv::Mat& image, const cv::Mat& painting, const std::string& name) {
  if (image.size() != painting.size())
    throw InputError(name, "is " + size_text(image.cols, image.rows) + ", the painting is " +
                               size_text(painting.cols, painting.rows));
}

void check_strokes_fit(const StrokeSet& s, const cv::Mat& painting, const std::string& name) {
  if (s.image_width != painting.cols || s.image_height != painting.rows)
    throw InputError(name, "is for a " + size_text(s.image_width, s.image_height) +
                               " image, but the painting is " +
                               size_text(painting.cols, painting.rows));
}

std::vector<Polyline> read_polygons_file(const std::string& path) {
  const auto doc = read_json_file(path);
  // Accept one polygon [[x,y],...], a list of them, or {"polygons": [...]}.
  const nlohmann::json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("polygons")) throw InputError(path, "expected a \"polygons\" key");
    list = &doc["polygons"];
  }
  if (!list->is_array() || list->empty())
    throw InputError(path, "expected a non-empty array of polygons");
  std::vector<Polyline> out;
  if ((*list)[0].is_array() && !(*list)[0].empty() && (*list)[0][0].is_number()) {
    out.push_back(json_points(*list, path));
  } else {
    for (std::size_t i = 0; i < list->size(); ++i)
      out.push_back(json_points((*list)[i], path + ": polygon " + std::to_string(i)));
  }
  return out;
}

void check_picture_output(const std::string& path) {
  if (path.empty()) return;
  if (!cv::haveImageWriter(path))
    throw InputError(path,
                     "is not a picture format this inkflow writes (give .png, .jpg, .tif, "
                     ".bmp or .webp)");
}

std::vector<std::string> project_inputs(const Project& p, const std::string& path) {
  return {path, p.resolve(p.painting), p.resolve(p.strokes), p.resolve(p.obstacle_mask)};
}

void check_not_an_input(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) return;
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    std::error_code ec;
    const bool same =
        std::filesystem::exists(output, ec) && std::filesystem::equivalent(output, in, ec) && !ec;
    if (same) throw InputError(output, "is also an input (" + in + "); give another path");
  }
}

}  // namespace inkflow::pipeline
