#include "core/painterly/bristle_brush.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

std::vector<cv::Mat> bristle_brushes(int count, std::uint64_t seed, int width, int height) {
  INKFLOW_CHECK(count > 0 && width >= 8 && height >= 4);
  std::vector<cv::Mat> out;
  for (int b = 0; b < count; ++b) {
    RandomStream rng(stream_key(seed, 0x62727368ULL /* "brsh" */, b));
    cv::Mat a(height, width, CV_32F, cv::Scalar(0));
    const int bristles = std::max(4, height / 2);
    for (int k = 0; k < bristles; ++k) {
      const double v0 = (k + rng.uniform(0.2, 0.8)) / bristles;  // across, [0, 1]
      const double load = rng.uniform(0.55, 1.0);
      const double thick = rng.uniform(0.6, 1.4) / bristles;
      const double dry_from = rng.uniform(0.55, 0.95);  // where this bristle starts to run dry
      const double phase = rng.uniform(0, 2 * M_PI);
      for (int x = 0; x < width; ++x) {
        const double u = (x + 0.5) / width;
        const double wob = 0.25 / bristles * std::sin(phase + 6.0 * u);
        double along = load;
        if (u > dry_from) along *= std::max(0.0, 1.0 - (u - dry_from) / (1.02 - dry_from));
        for (int y = 0; y < height; ++y) {
          const double v = (y + 0.5) / height;
          const double d = (v - v0 - wob) / thick;
          a.at<float>(y, x) += static_cast<float>(along * std::exp(-d * d));
        }
      }
    }
    // Soft sides and rounded ends (the paint's own footprint).
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double u = (x + 0.5) / width, v = (y + 0.5) / height;
        const double side = std::clamp((0.5 - std::abs(v - 0.5)) / 0.12, 0.0, 1.0);
        const double head = std::clamp(u / 0.08, 0.0, 1.0);
        const double tail = std::clamp((1 - u) / 0.05, 0.0, 1.0);
        float& p = a.at<float>(y, x);
        p = static_cast<float>(std::min(1.0, static_cast<double>(p)) * side * std::sqrt(head) *
                               tail);
      }
    cv::Mat m;
    a.convertTo(m, CV_8U, 255.0);
    out.push_back(m);
  }
  return out;
}

}  // namespace inkflow
