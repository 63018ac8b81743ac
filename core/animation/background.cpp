#include "core/animation/background.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "core/error.h"

namespace inkflow {

cv::Mat stroke_mask(const std::vector<SkeletalStroke>& strokes, cv::Size size, int margin) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  for (const auto& s : strokes)
    for (const auto& t : s.flesh.triangles) {
      cv::Point p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = cv::Point(cvRound(s.flesh.vertices[t[k]].x), cvRound(s.flesh.vertices[t[k]].y));
      cv::fillConvexPoly(m, p, 3, cv::Scalar(255), cv::LINE_8);
    }
  if (margin > 0)
    cv::dilate(
        m, m,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1)));
  return m;
}

cv::Mat inpaint_strokes(const cv::Mat& painting, const std::vector<SkeletalStroke>& strokes,
                        const BackgroundOptions& o, const cv::Mat& keep) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  INKFLOW_CHECK(keep.empty() || (keep.type() == CV_8UC1 && keep.size() == painting.size()));
  cv::Mat mask = stroke_mask(strokes, painting.size(), o.margin);
  if (!keep.empty()) mask.setTo(0, keep);
  cv::Mat out;
  cv::inpaint(painting, mask, out, o.inpaint_radius, cv::INPAINT_TELEA);
  return out;
}

}  // namespace inkflow
