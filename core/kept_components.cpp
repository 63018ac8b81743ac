#include "core/kept_components.h"

#include "core/error.h"

namespace inkflow {

cv::Mat kept_components(const cv::Mat& labels, const std::vector<uchar>& keep) {
  INKFLOW_CHECK_EQ(labels.type(), CV_32S);
  cv::Mat out(labels.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* po = out.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) po[x] = keep[l[x]] ? 255 : 0;
  }
  return out;
}

}  // namespace inkflow
