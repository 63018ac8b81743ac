#include "core/field/gradient_field.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"

namespace inkflow {

FlowGrid gradient_normal_field(const cv::Mat& image, int nx, int ny, const Rect& region,
                               double sigma) {
  INKFLOW_CHECK(image.depth() == CV_8U && sigma > 0);
  cv::Mat f;
  image.convertTo(f, CV_32F);
  std::vector<cv::Mat> ch;
  cv::split(f, ch);
  cv::Mat jxx = cv::Mat::zeros(image.size(), CV_32F), jxy = jxx.clone(), jyy = jxx.clone();
  for (const auto& c : ch) {
    cv::Mat gx, gy;
    cv::Sobel(c, gx, CV_32F, 1, 0, 3);
    cv::Sobel(c, gy, CV_32F, 0, 1, 3);
    jxx += gx.mul(gx), jxy += gx.mul(gy), jyy += gy.mul(gy);
  }
  for (cv::Mat* m : {&jxx, &jxy, &jyy}) cv::GaussianBlur(*m, *m, {0, 0}, sigma);
  FlowGrid g(nx, ny, region);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 c = g.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x), 0, image.cols - 1);
      const int y = std::clamp(static_cast<int>(c.y), 0, image.rows - 1);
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
