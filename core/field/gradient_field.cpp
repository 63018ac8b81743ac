#include "core/field/gradient_field.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

FlowGrid gradient_normal_field(const cv::Mat& image, int nx, int ny, const Rect& region,
                               double sigma) {
  INKFLOW_CHECK(image.depth() == CV_8U && sigma > 0);
  // Only the grid's rectangle (and the blur's reach round it) is needed.
  const int m = static_cast<int>(std::ceil(3 * sigma)) + 2;
  const cv::Rect roi =
      cv::Rect(region.x - m, region.y - m, region.width + 2 * m, region.height + 2 * m) &
      cv::Rect(0, 0, image.cols, image.rows);
  FlowGrid g(nx, ny, region);
  if (roi.area() == 0) {
    for (std::size_t k = 0; k < g.size(); ++k) g.u[k] = 1, g.v[k] = 0;
    return g;
  }
  cv::Mat f;
  image(roi).convertTo(f, CV_32F);
  std::vector<cv::Mat> ch;
  cv::split(f, ch);
  cv::Mat jxx = cv::Mat::zeros(roi.size(), CV_32F), jxy = jxx.clone(), jyy = jxx.clone();
  for (const auto& c : ch) {
    cv::Mat gx, gy;
    cv::Sobel(c, gx, CV_32F, 1, 0, 3);
    cv::Sobel(c, gy, CV_32F, 0, 1, 3);
    jxx += gx.mul(gx), jxy += gx.mul(gy), jyy += gy.mul(gy);
  }
  for (cv::Mat* t : {&jxx, &jxy, &jyy}) cv::GaussianBlur(*t, *t, {0, 0}, sigma);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = g.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x) - roi.x, 0, roi.width - 1);
      const int y = std::clamp(static_cast<int>(c.y) - roi.y, 0, roi.height - 1);
      const double a = jxx.at<float>(y, x), b = jxy.at<float>(y, x), d = jyy.at<float>(y, x);
      if (a + d < 1e-6) {
        g.set(i, j, {1, 0});
        continue;
      }
      const double theta = 0.5 * std::atan2(2 * b, a - d);  // the gradient's axis
      g.set(i, j, {-std::sin(theta), std::cos(theta)});     // normal to it
    }
  return g;
}

FlowGrid constant_field(int nx, int ny, const Rect& region, double angle_deg) {
  FlowGrid g(nx, ny, region);
  const double a = angle_deg * M_PI / 180.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.set(i, j, {std::cos(a), std::sin(a)});
  return g;
}

}  // namespace inkflow
