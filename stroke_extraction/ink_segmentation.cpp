#include "stroke_extraction/ink_segmentation.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"
#include "core/kept_components.h"

namespace inkflow {

InkSegmentation segment_ink(const cv::Mat& density, double noise, const InkSegmentationOptions& o) {
  INKFLOW_CHECK_EQ(density.type(), CV_32F);
  InkSegmentation out;
  // Automatic thresholds follow the paper noise, within sane bounds.
  out.low = o.low > 0 ? o.low : std::clamp(4.0 * noise, 0.12, 0.25);
  out.high = o.high > 0 ? o.high : std::clamp(8.0 * noise, 0.24, 0.4);
  if (out.high < out.low) out.high = out.low;
  cv::Mat d;  // a new buffer: the caller's density map stays unsmoothed
  if (o.smooth_sigma > 0) {
    cv::GaussianBlur(density, d, cv::Size(0, 0), o.smooth_sigma);
  } else {
    d = density;
  }
  const cv::Mat weak = d > out.low;
  const cv::Mat strong = d > out.high;
  cv::Mat labels;
  const int n = cv::connectedComponents(weak, labels, 8, CV_32S);
  std::vector<uchar> keep(n, 0);
  std::vector<int> area(n, 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const uchar* s = strong.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      ++area[l[x]];
      if (s[x]) keep[l[x]] = 1;
    }
  }
  keep[0] = 0;
  for (int i = 1; i < n; ++i)
    if (area[i] < o.min_area) keep[i] = 0;
  out.mask = kept_components(labels, keep);
  // Fill small enclosed holes: paper components that do not touch the border and are tiny.
  cv::Mat paper = out.mask == 0, plabels, stats, cents;
  const int np = cv::connectedComponentsWithStats(paper, plabels, stats, cents, 4, CV_32S);
  std::vector<char> fill(np, 0);
  for (int i = 1; i < np; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const bool border = x == 0 || y == 0 || x + w == paper.cols || y + h == paper.rows;
    fill[i] = !border && stats.at<int>(i, cv::CC_STAT_AREA) <= o.max_hole_area;
  }
  for (int y = 0; y < plabels.rows; ++y) {
    const int* l = plabels.ptr<int>(y);
    uchar* m = out.mask.ptr<uchar>(y);
    for (int x = 0; x < plabels.cols; ++x)
      if (fill[l[x]]) m[x] = 255;
  }
  return out;
}

}  // namespace inkflow
