// Development tool (not a test): decodes a video inkflow wrote (FFmpeg's
// libraries, core/video_reader.h) and compares it with the PNG frames it was
// encoded from: PSNR, the loop's wrap against the largest neighbouring step
// (over the pixels that move), and how much still paper changes.
//   video_score VIDEO FRAMES_DIR
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"
#include "core/image_io.h"
#include "core/video_reader.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: video_score VIDEO FRAMES_DIR\n");
    return 2;
  }
  try {
    inkflow::VideoReader reader(argv[1]);
    std::vector<cv::Mat> src, dec;
    for (int t = 0;; ++t) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", t);
      const auto p = std::filesystem::path(argv[2]) / name;
      if (!std::filesystem::exists(p)) break;
      src.push_back(inkflow::read_image_bgr(p.string()));
    }
    while (auto f = reader.next()) dec.push_back(*f);
    const std::size_t n = std::min(src.size(), dec.size());
    if (n < 2) throw inkflow::InputError(argv[2], "fewer than 2 frames to compare");
    auto grey = [](const cv::Mat& m) {
      cv::Mat g;
      cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
      return g;
    };
    cv::Mat still(src[0].size(), CV_8U, cv::Scalar(255));
    for (std::size_t t = 1; t < n; ++t) still.setTo(0, grey(src[t]) != grey(src[0]));
    const cv::Mat moving = still == 0;
    auto mad = [&](const cv::Mat& a, const cv::Mat& b, const cv::Mat& m) {
      cv::Mat d;
      cv::absdiff(grey(a), grey(b), d);
      return cv::mean(d, m)[0];
    };
    double psnr = 0, lo = 1e9, step = 0, still_change = 0;
    for (std::size_t t = 0; t < n; ++t) {
      const double p = cv::PSNR(dec[t], src[t]);
      psnr += p / n, lo = std::min(lo, p);
      if (t > 0) {
        step = std::max(step, mad(dec[t], dec[t - 1], moving));
        still_change = std::max(still_change, mad(dec[t], dec[t - 1], still));
      }
      still_change = std::max(still_change, mad(dec[t], dec[0], still));
    }
    const double jump = mad(dec[n - 1], dec[0], moving);
    std::printf(
        "%s: %zu frames (%zu decoded), %s, %s; PSNR %.2f dB mean, %.2f lowest; wrap %.3f grey vs "
        "largest step %.3f (%.2fx) over the %.1f%% that moves; still paper changes <= %.3f grey\n",
        argv[1], n, dec.size(), reader.codec().c_str(), reader.colour_tags().c_str(), psnr, lo,
        jump, step, step > 0 ? jump / step : 0.0, 100.0 * cv::countNonZero(moving) / moving.total(),
        still_change);
  } catch (const inkflow::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
