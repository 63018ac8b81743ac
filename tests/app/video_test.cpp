// The encoded outputs (issue 13, items 1 and 2): what a player decodes from
// inkflow's video files, compared with the frames the renderer drew. Decoded
// with FFmpeg's libraries (core/video_reader.h) in the test itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/output_size.h"
#include "core/error.h"
#include "core/video_reader.h"
#include "core/video_writer.h"
#include "tests/fixtures/synthetic_project.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

double mad(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat d;
  cv::absdiff(grey(a), grey(b), d);
  return cv::mean(d, mask)[0];
}

double psnr(const cv::Mat& a, const cv::Mat& b) {
  return cv::PSNR(a, b);
}

struct Rendered {
  std::vector<cv::Mat> frames;
  cv::Mat region;  ///< where the water may change
};

/// The frames of a synthetic project as `inkflow animate --loop` draws them.
Rendered render_loop(int frames, double fps) {
  SynthOptions o;
  o.seed = 41;
  o.strokes = 60;
  const test::SyntheticProject sp = test::write_synthetic_project(o, "inkflow_video_41");
  NullProgress np;
  const auto scene = pipeline::prepare_animation(sp.project, sp.file, frames, 1u, np, fps);
  const int W = scene->painting.cols & ~1, H = scene->painting.rows & ~1;
  pipeline::FrameRenderer r(*scene, W, H);
  Rendered out;
  for (int t = 0; t < frames; ++t) out.frames.push_back(r.render(t));
  cv::resize(scene->region, out.region, cv::Size(W, H), 0, 0, cv::INTER_NEAREST);
  return out;
}

std::vector<cv::Mat> encode_decode(const std::vector<cv::Mat>& frames, const std::string& path,
                                   double fps, bool loop, const VideoOptions& o = {},
                                   std::vector<int>* keyframes = nullptr) {
  {
    VideoWriter w(path, video_format_for_path(path),
                  {frames[0].cols, frames[0].rows, fps, static_cast<int>(frames.size()), loop}, o);
    for (const auto& f : frames) w.write(f);
    w.finish();
  }
  VideoReader r(path);
  std::vector<cv::Mat> out;
  while (auto f = r.next()) {
    if (keyframes && r.last_was_keyframe()) keyframes->push_back(static_cast<int>(out.size()));
    out.push_back(*f);
  }
  return out;
}

/// Pixels that never change in the rendered frames: the still paper.
cv::Mat still_pixels(const std::vector<cv::Mat>& frames) {
  cv::Mat still(frames[0].size(), CV_8U, cv::Scalar(255));
  for (std::size_t t = 1; t < frames.size(); ++t) {
    cv::Mat d;
    cv::absdiff(frames[t], frames[0], d);
    cv::Mat any;
    cv::transform(d, any, cv::Matx13f(1, 1, 1));
    still.setTo(0, any > 0);
  }
  return still;
}

TEST(Video, LoopIsSeamlessInTheDecodedMp4) {
  const int n = 90;
  const double fps = 30;
  const Rendered r = render_loop(n, fps);
  const std::string path = (fs::temp_directory_path() / "inkflow_video_loop.mp4").string();
  std::vector<int> keys;
  const auto dec = encode_decode(r.frames, path, fps, true, {}, &keys);
  ASSERT_EQ(dec.size(), r.frames.size());
  ASSERT_EQ(dec[0].size(), r.frames[0].size());
  EXPECT_EQ(keys, std::vector<int>{0}) << "a loop has one keyframe, its first frame";
  {
    VideoReader probe(path);
    EXPECT_EQ(probe.colour_tags(), "bt709/bt709/bt709/tv");
    // faststart: the index (moov) before the media (mdat), for the web.
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  }
  const cv::Mat still = still_pixels(r.frames);
  ASSERT_GT(cv::countNonZero(still), still.total() / 4);
  double worst_step = 0, worst_still = 0, mean_psnr = 0, min_psnr = 1e9;
  for (int t = 0; t < n; ++t) {
    if (t > 0) worst_step = std::max(worst_step, mad(dec[t - 1], dec[t], r.region));
    // Still paper against every other decoded frame: against the first and the previous.
    worst_still = std::max(worst_still, mad(dec[t], dec[0], still));
    if (t > 0) worst_still = std::max(worst_still, mad(dec[t], dec[t - 1], still));
    const double p = psnr(dec[t], r.frames[t]);
    mean_psnr += p / n;
    min_psnr = std::min(min_psnr, p);
  }
  const double jump = mad(dec[n - 1], dec[0], r.region);
  std::printf(
      "decoded loop: last -> first %.3f grey, largest neighbour step %.3f, still paper changes "
      "at most %.3f grey, PSNR %.2f dB mean (%.2f lowest), %.0f kbit/s\n",
      jump, worst_step, worst_still, mean_psnr, min_psnr,
      fs::file_size(path) * 8.0 / 1000 / (n / fps));
  EXPECT_GT(worst_step, 0.01) << "the water must move";
  EXPECT_LE(jump, 1.2 * worst_step);
  EXPECT_LE(worst_still, 0.5);
  EXPECT_GE(mean_psnr, 45.0);
  fs::remove(path);
}

TEST(Video, LongClipsGetKeyframesWithoutAPulseOnStillPaper) {
  // 25 s at 4 fps: past 20 s a keyframe comes every 10 s (frames 0, 40, 80).
  const int n = 100;
  const double fps = 4;
  const Rendered r = render_loop(n, fps);
  const std::string path = (fs::temp_directory_path() / "inkflow_video_long.mp4").string();
  std::vector<int> keys;
  const auto dec = encode_decode(r.frames, path, fps, false, {}, &keys);
  ASSERT_EQ(dec.size(), r.frames.size());
  EXPECT_EQ(keys, (std::vector<int>{0, 40, 80}));
  const cv::Mat still = still_pixels(r.frames);
  double pulse = 0;
  for (int k : keys)
    if (k > 0) pulse = std::max(pulse, mad(dec[k], dec[k - 1], still));
  std::printf("keyframes at 0, 40, 80: still paper changes by %.3f grey at a keyframe\n", pulse);
  EXPECT_LE(pulse, 0.5);
  fs::remove(path);
}

TEST(Video, EveryFormatWritesWhatItsExtensionSays) {
  const Rendered r = render_loop(12, 12);
  struct Case {
    const char* ext;
    const char* codec;
    double min_psnr;
  };
  for (const Case& c : {Case{".mp4", "h264", 45}, Case{".webm", "vp9", 40},
                        Case{".mov", "prores", 45}, Case{".mkv", "ffv1", 99}}) {
    const std::string path =
        (fs::temp_directory_path() / (std::string("inkflow_video_fmt") + c.ext)).string();
    const auto dec = encode_decode(r.frames, path, 12, true);
    VideoReader probe(path);
    EXPECT_EQ(probe.codec(), c.codec) << c.ext;
    EXPECT_NEAR(probe.fps(), 12.0, 1e-6) << c.ext;
    ASSERT_EQ(dec.size(), r.frames.size()) << c.ext;
    double worst = 1e9;
    for (std::size_t t = 0; t < dec.size(); ++t) {
      const double p =
          cv::norm(dec[t], r.frames[t], cv::NORM_INF) == 0 ? 1e9 : psnr(dec[t], r.frames[t]);
      worst = std::min(worst, p);
    }
    std::printf("%s (%s): lowest PSNR %.2f dB, %ju bytes\n", c.ext, c.codec, std::min(worst, 999.0),
                static_cast<std::uintmax_t>(fs::file_size(path)));
    EXPECT_GE(worst, c.min_psnr) << c.ext;
    fs::remove(path);
  }
  // The animated WebP preview: FFmpeg 5.1 cannot decode animated WebP, so
  // read its RIFF chunks: an ANIM header that loops forever and one ANMF
  // frame per frame.
  const std::string webp = (fs::temp_directory_path() / "inkflow_video_fmt.webp").string();
  {
    VideoWriter w(webp, VideoFormat::kWebp, {r.frames[0].cols, r.frames[0].rows, 12, 12, true});
    for (const auto& f : r.frames) w.write(f);
    w.finish();
  }
  std::ifstream in(webp, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 12u);
  EXPECT_EQ(bytes.substr(0, 4), "RIFF");
  EXPECT_EQ(bytes.substr(8, 4), "WEBP");
  const std::size_t anim = bytes.find("ANIM");
  ASSERT_NE(anim, std::string::npos);
  EXPECT_EQ(bytes[anim + 12], 0);  // loop count, low byte: 0 = forever
  EXPECT_EQ(bytes[anim + 13], 0);
  int anmf = 0;
  for (std::size_t at = bytes.find("ANMF"); at != std::string::npos;
       at = bytes.find("ANMF", at + 4))
    ++anmf;
  EXPECT_EQ(anmf, 12);
  fs::remove(webp);
}

TEST(Video, UnknownExtensionIsAnInputErrorNamingTheFile) {
  try {
    video_format_for_path("/tmp/clip.avi");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "/tmp/clip.avi");
    EXPECT_NE(std::string(e.what()).find(".webm"), std::string::npos);
  }
  EXPECT_EQ(video_format_for_path("a/B.MP4"), VideoFormat::kH264);
}

// Issue 18: a full disk is a failed run (WriteError, exit 1), not bad input.
TEST(Video, AFullDiskIsAWriteErrorNotATruncatedFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  cv::Mat f(64, 64, CV_8UC3);
  cv::randu(f, 0, 255);
  EXPECT_THROW(
      {
        VideoWriter w("/dev/full", VideoFormat::kH264, {64, 64, 30, 60, false});
        for (int t = 0; t < 60; ++t) w.write(f);
        w.finish();
      },
      WriteError);
}

TEST(OutputSize, KeepsTheAspectRatioFittedOrPadded) {
  using pipeline::FitMode;
  // A 2400 x 768 scroll into 1920 x 1080: 1920 x 614, centred on bars.
  const auto pad = pipeline::output_frame({2400, 768}, cv::Size(1920, 1080), FitMode::kPad, true);
  EXPECT_EQ(pad.frame, cv::Size(1920, 1080));
  EXPECT_EQ(pad.content, cv::Rect(0, 233, 1920, 614));
  const auto fit = pipeline::output_frame({2400, 768}, cv::Size(1920, 1080), FitMode::kFit, true);
  EXPECT_EQ(fit.frame, cv::Size(1920, 614));
  EXPECT_NEAR(static_cast<double>(fit.content.width) / fit.content.height, 2400.0 / 768, 0.01);
  // No size asked: the painting's own, capped at 1920 wide, even.
  const auto own = pipeline::output_frame({2401, 1517}, std::nullopt, FitMode::kPad, true);
  EXPECT_EQ(own.frame, cv::Size(1920, 1212));
  const auto small = pipeline::output_frame({641, 401}, std::nullopt, FitMode::kPad, true);
  EXPECT_EQ(small.frame, cv::Size(640, 400));
  cv::Mat img(614, 1920, CV_8UC3, cv::Scalar(200, 200, 200));
  const cv::Mat placed = pipeline::place_in_frame(img, pad);
  EXPECT_EQ(placed.size(), cv::Size(1920, 1080));
  EXPECT_EQ(placed.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(placed.at<cv::Vec3b>(540, 960), cv::Vec3b(200, 200, 200));
}

}  // namespace
}  // namespace inkflow
