#include "app/input_checks.h"

#include <sstream>

#include <cmath>

#include "core/error.h"

namespace inkflow::app {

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

Vec2 parse_direction(const std::string& text) {
  const auto dir = parse_vec2(text);
  if (!dir || !std::isfinite(dir->x) || !std::isfinite(dir->y) || norm(*dir) == 0)
    throw InputError("--direction " + text, "expected a non-zero dx,dy");
  return normalized(*dir);
}

cv::Size parse_size(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream s(text);
  std::string rest;
  if (!(s >> w >> x >> h) || x != 'x' || (s >> rest) || w < 16 || h < 16 || w > 7680 || h > 4320)
    throw InputError(option + " " + text, "expected WxH between 16x16 and 7680x4320");
  return {w, h};
}

}  // namespace inkflow::app
