#include "app/pipeline/input_checks.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::vector<Scribble> read_scribbles_file(const std::string& path, int width, int height) {
  const auto doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("scribbles"))
    throw InputError(path, "expected {\"scribbles\": [{\"path\": [[x,y],...], \"speed\": s}]}");
  const auto& list = json_array(doc, "scribbles", path);
  std::vector<Scribble> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string src = path + ": scribbles[" + std::to_string(i) + "]";
    if (!list[i].is_object()) throw InputError(src, "expected an object");
    Scribble s;
    if (!list[i].contains("path")) throw InputError(src, "missing \"path\"");
    s.path = json_points(list[i]["path"], src + ".path");
    if (s.path.size() < 2) throw InputError(src + ".path", "needs at least 2 points");
    for (const auto& p : s.path)
      if (p.x < 0 || p.y < 0 || p.x >= width || p.y >= height)
        throw InputError(src + ".path", "point off the painting");
    s.speed = list[i].contains("speed") ? json_number(list[i], "speed", src) : 1.0;
    if (list[i].contains("radius")) s.radius = json_number(list[i], "radius", src);
    if (const auto bad = scribble_value_problem(s))
      throw InputError(src + "." + bad->first, bad->second);
    out.push_back(std::move(s));
  }
  return out;
}

std::string lines_note(const Vec2& given, const Vec2& used, bool perpendicular, const Vec2& lines,
                       double min_deg) {
  if (norm(lines) == 0 || norm(given) == 0 || norm(used) == 0) return "";
  const Vec2 u = normalized(used);
  const Vec2 told = perpendicular ? perp(u) : u;  // the lines' orientation water was told along
  const double off = std::acos(std::clamp(std::abs(dot(told, lines)), 0.0, 1.0)) * 180.0 / M_PI;
  if (off <= min_deg) return "";
  // The flow that follows the lines, in the sense nearest the one typed.
  const Vec2 flow = normalized(given);
  Vec2 f = perpendicular ? perp(lines) : lines;
  if (dot(f, flow) < 0) f = f * -1.0;
  char text[400];
  std::snprintf(text, sizeof text,
                "no water strokes along the direction given (%.1f deg, y down); most painted lines "
                "in the region run at %.1f deg, %.0f deg from it: if they are the water's, give "
                "--direction %.3f,%.3f",
                std::atan2(flow.y, flow.x) * 180.0 / M_PI,
                std::atan2(lines.y, lines.x) * 180.0 / M_PI, off, f.x, f.y);
  return text;
}

std::string direction_note(const Vec2& given, const Vec2& used) {
  const double a = std::atan2(given.y, given.x) * 180.0 / M_PI;
  const double b = std::atan2(used.y, used.x) * 180.0 / M_PI;
  double d = std::abs(a - b);
  d = std::min(d, 360.0 - d);
  if (d < 0.5) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "the painted lines run at %.1f deg (y down); water was told along them, not "
                "along the direction given (%.1f deg)",
                b, a);
  return text;
}

}  // namespace inkflow::pipeline
