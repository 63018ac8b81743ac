// Litwinowicz's (1997) edge measure, cleaned (issue 15): the image blurred
// by a Gaussian of radius 8, its Sobel gradient magnitude, that blurred by a
// Gaussian of radius 4, and values below 6 set to 0. Strokes are clipped
// where it falls after rising (they crossed an edge), and regions grow from
// seed pixels until it exceeds G.
#pragma once

#include <opencv2/core.hpp>

#include "core/options_schema.h"

namespace inkflow {

struct CleanedSobelOptions {
  int pre_radius = 8;   ///< the first blur's radius, px (Gaussian sigma = radius / 2)
  int post_radius = 4;  ///< the second blur's radius, px (sigma = radius / 2)
  double floor = 6.0;   ///< values below it become 0
  bool colour = true;   ///< the largest of the channels' magnitudes (else the grey image's)

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("pre_radius", pre_radius, {"px", Range::between(0, 64), "first blur radius (sigma = r / 2)"});
    v("post_radius", post_radius,
      {"px", Range::between(0, 64), "second blur radius (sigma = r / 2)"});
    v("floor", floor, {"", Range::at_least(0), "values below it become 0"});
    v("colour", colour, {"", {}, "the largest channel magnitude (else the grey image's)"});
  }
};

/// The cleaned Sobel values of image (CV_8UC3 or CV_8UC1), CV_32F of its
/// size. The magnitude is |(S_x, S_y)| / 4 of OpenCV's 3 x 3 Sobel (grey
/// levels per two pixels: a 100-grey step blurred to sigma 4 peaks near 20).
cv::Mat cleaned_sobel(const cv::Mat& image, const CleanedSobelOptions& options = {});

}  // namespace inkflow
