#include "app/pipeline/output_size.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow::pipeline {

namespace {
int round_size(double v, bool even) {
  int n = std::max(2, static_cast<int>(std::lround(v)));
  if (even) n &= ~1;
  return std::max(2, n);
}
}  // namespace

OutputFrame output_frame(const cv::Size& painting, const std::optional<cv::Size>& asked,
                         FitMode mode, bool even, int max_width) {
  INKFLOW_CHECK(painting.width > 0 && painting.height > 0);
  OutputFrame f;
  cv::Size box = asked ? *asked : painting;
  if (!asked && box.width > max_width)
    box = {max_width,
           static_cast<int>(std::lround(painting.height * double(max_width) / painting.width))};
  const double s = std::min(static_cast<double>(box.width) / painting.width,
                            static_cast<double>(box.height) / painting.height);
  cv::Size content(round_size(painting.width * s, even), round_size(painting.height * s, even));
  if (!asked || mode == FitMode::kFit) {
    f.frame = content;
    f.content = {0, 0, content.width, content.height};
    return f;
  }
  f.frame = {round_size(box.width, even), round_size(box.height, even)};
  content.width = std::min(content.width, f.frame.width);
  content.height = std::min(content.height, f.frame.height);
  f.content = {(f.frame.width - content.width) / 2, (f.frame.height - content.height) / 2,
               content.width, content.height};
  return f;
}

cv::Mat place_in_frame(const cv::Mat& image, const OutputFrame& frame, const cv::Scalar& pad) {
  INKFLOW_CHECK(image.cols == frame.content.width && image.rows == frame.content.height);
  if (frame.content.size() == frame.frame) return image;
  cv::Mat out(frame.frame, image.type(), pad);
  image.copyTo(out(frame.content));
  return out;
}

}  // namespace inkflow::pipeline
