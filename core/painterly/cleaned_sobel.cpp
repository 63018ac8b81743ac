#include "core/painterly/cleaned_sobel.h"

#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

namespace {

void blur(cv::Mat& m, int radius) {
  if (radius <= 0) return;
  cv::GaussianBlur(m, m, {2 * radius + 1, 2 * radius + 1}, radius / 2.0, radius / 2.0,
                   cv::BORDER_REFLECT);
}

}  // namespace

cv::Mat cleaned_sobel(const cv::Mat& image, const CleanedSobelOptions& o) {
  INKFLOW_CHECK(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3));
  cv::Mat f;
  if (o.colour || image.channels() == 1)
    image.convertTo(f, CV_32F);
  else {
    cv::Mat g;
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
    g.convertTo(f, CV_32F);
  }
  blur(f, o.pre_radius);
  std::vector<cv::Mat> ch;
  cv::split(f, ch);
  cv::Mat mag = cv::Mat::zeros(image.size(), CV_32F);
  for (const auto& c : ch) {
    cv::Mat gx, gy, m;
    cv::Sobel(c, gx, CV_32F, 1, 0, 3, 0.25, 0, cv::BORDER_REFLECT);
    cv::Sobel(c, gy, CV_32F, 0, 1, 3, 0.25, 0, cv::BORDER_REFLECT);
    cv::magnitude(gx, gy, m);
    mag = cv::max(mag, m);
  }
  blur(mag, o.post_radius);
  mag.setTo(0, mag < o.floor);
  return mag;
}

}  // namespace inkflow
