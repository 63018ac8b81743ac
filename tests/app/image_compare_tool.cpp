// Test tool: compares two screenshots.
//   image_compare A.png B.png                    -> "mean GREY"
//   image_compare A.png B.png MASK.png [MASK2...] -> also "changed N inside FRACTION":
//     pixels whose grey differs by more than 10, and the fraction of them
//     inside the masks' union (white > 127), grown by 2 px.
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: image_compare A.png B.png [MASK.png ...]\n");
    return 2;
  }
  try {
    const cv::Mat a = inkflow::read_image_gray(argv[1]), b = inkflow::read_image_gray(argv[2]);
    if (a.size() != b.size())
      throw inkflow::InputError(argv[2], "is not the size of " + std::string(argv[1]));
    cv::Mat d;
    cv::absdiff(a, b, d);
    std::printf("mean %.3f", cv::mean(d)[0]);
    if (argc > 3) {
      cv::Mat mask = cv::Mat::zeros(a.size(), CV_8U);
      for (int k = 3; k < argc; ++k) {
        const cv::Mat m = inkflow::read_image_gray(argv[k]);
        if (m.size() != a.size())
          throw inkflow::InputError(argv[k], "is not the screenshots' size");
        mask |= m > 127;
      }
      cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
      const cv::Mat changed = d > 10;
      const int n = cv::countNonZero(changed);
      const int in = cv::countNonZero(changed & mask);
      std::printf(" changed %d inside %.4f", n, n ? static_cast<double>(in) / n : 1.0);
    }
    std::printf("\n");
  } catch (const inkflow::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
