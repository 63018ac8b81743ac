#include "stroke_extraction/water_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/kept_components.h"

namespace inkflow {

cv::Mat rough_ink(const cv::Mat& density, const cv::Mat& ink, const Vec2& direction,
                  bool perpendicular, const WaterMaskOptions& o) {
  INKFLOW_CHECK_EQ(density.type(), CV_32F);
  INKFLOW_CHECK(ink.type() == CV_8UC1 && ink.size() == density.size());
  cv::Mat d;
  cv::GaussianBlur(density, d, {0, 0}, 1.0);
  cv::Mat gx, gy;
  cv::Sobel(d, gx, CV_32F, 1, 0, 3);
  cv::Sobel(d, gy, CV_32F, 0, 1, 3);
  cv::Mat jxx = gx.mul(gx), jxy = gx.mul(gy), jyy = gy.mul(gy);
  const double s = o.orientation_sigma;
  cv::GaussianBlur(jxx, jxx, {0, 0}, s);
  cv::GaussianBlur(jxy, jxy, {0, 0}, s);
  cv::GaussianBlur(jyy, jyy, {0, 0}, s);
  const Vec2 flow = normalized(direction);
  // The line direction the painter drew along: the flow, or across it.
  const Vec2 along = perpendicular ? perp(flow) : flow;
  const double cos_aligned = std::cos(o.aligned_deg * M_PI / 180.0);
  cv::Mat out(density.size(), CV_32F, cv::Scalar(0));
  for (int y = 0; y < density.rows; ++y) {
    const float* pd = density.ptr<float>(y);
    const uchar* pm = ink.ptr<uchar>(y);
    const float* a = jxx.ptr<float>(y);
    const float* b = jxy.ptr<float>(y);
    const float* c = jyy.ptr<float>(y);
    float* po = out.ptr<float>(y);
    for (int x = 0; x < density.cols; ++x) {
      if (!pm[x]) continue;
      // Eigen-analysis of [[a b][b c]]: the dominant gradient direction is
      // across the line; the line runs along the other eigenvector.
      const double tr = a[x] + c[x];
      const double det_term = std::sqrt((a[x] - c[x]) * (a[x] - c[x]) + 4.0 * b[x] * b[x]);
      const double coherence = tr > 1e-12 ? det_term / tr : 0.0;
      const double theta = 0.5 * std::atan2(2.0 * b[x], a[x] - c[x]);  // gradient angle
      const Vec2 line{-std::sin(theta), std::cos(theta)};
      const double alignment = std::abs(dot(line, along));
      // Coherent ink along the flow is water-like; the rest is rough.
      const double waterlike = coherence > 0.35 && alignment >= cos_aligned ? 1.0 : 0.0;
      po[x] = static_cast<float>(pd[x] * (1.0 - waterlike));
    }
  }
  return out;
}

cv::Mat chromaticity_distance(const cv::Mat& painting, const cv::Mat& density,
                              const cv::Mat& region, double sigma) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  cv::Mat f;
  painting.convertTo(f, CV_32FC3);
  cv::GaussianBlur(f, f, {0, 0}, sigma);
  cv::Mat ch[3];
  cv::split(f, ch);
  const cv::Mat sum = ch[0] + ch[1] + ch[2] + 1.0;
  const cv::Mat b = ch[0] / sum * 100.0, g = ch[1] / sum * 100.0;
  // The paper's chromaticity: medians over the region's paper.
  std::vector<float> bs, gs;
  for (int y = 0; y < painting.rows; y += 2)
    for (int x = 0; x < painting.cols; x += 2)
      if (region.at<uchar>(y, x) && density.at<float>(y, x) < 0.1f) {
        bs.push_back(b.at<float>(y, x));
        gs.push_back(g.at<float>(y, x));
      }
  cv::Mat out(painting.size(), CV_32F, cv::Scalar(0));
  if (bs.empty()) return out;
  auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const float mb = median(bs), mg = median(gs);
  cv::Mat db = b - mb, dg = g - mg;
  cv::sqrt(db.mul(db) + dg.mul(dg), out);
  return out;
}

cv::Mat estimate_water_mask(const cv::Mat& painting, const cv::Mat& density, const cv::Mat& rough,
                            const cv::Mat& masses, const cv::Mat& region,
                            const WaterMaskOptions& o) {
  INKFLOW_CHECK(region.type() == CV_8UC1 && region.size() == density.size());
  INKFLOW_CHECK(rough.type() == CV_32F && rough.size() == density.size());
  INKFLOW_CHECK(masses.empty() || (masses.type() == CV_8UC1 && masses.size() == density.size()));
  const int r = std::max(1, static_cast<int>(std::lround(o.clutter_radius)));
  cv::Mat clutter;
  cv::boxFilter(rough, clutter, CV_32F, {2 * r + 1, 2 * r + 1}, {-1, -1}, true, cv::BORDER_REFLECT);
  cv::Mat land = clutter > o.clutter_threshold;
  if (o.colour_threshold > 0)
    land |= chromaticity_distance(painting, density, region, o.colour_sigma) > o.colour_threshold;
  if (!masses.empty()) {
    const int m = std::max(0, static_cast<int>(std::lround(o.mass_margin)));
    cv::Mat grown;
    cv::dilate(masses, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * m + 1, 2 * m + 1}));
    land |= grown;
  }
  const int cr = std::max(1, static_cast<int>(std::lround(o.close_radius)));
  cv::morphologyEx(land, land, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * cr + 1, 2 * cr + 1}));
  cv::Mat water = (region != 0) & (land == 0);
  cv::morphologyEx(water, water, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  // Drop slivers: components smaller than a fraction of the region.
  const double min_area = std::max(200.0, o.min_area_fraction * cv::countNonZero(region));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(water, labels, stats, centroids, 4, CV_32S);
  std::vector<uchar> keep(n, 0);
  for (int c = 1; c < n; ++c) keep[c] = stats.at<int>(c, cv::CC_STAT_AREA) >= min_area;
  return kept_components(labels, keep);
}

}  // namespace inkflow
