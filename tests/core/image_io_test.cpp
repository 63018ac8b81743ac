// Scans as museums have them (issue 13, item 7): 8- and 16-bit TIFF, tiled
// or not, PNG, JPEG, an embedded ICC profile converted to sRGB, and a
// 20000-px-wide scroll read in little more than its 8-bit size.
#include "core/image_io.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/icc_profile.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

void put32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<unsigned char>(v >> (24 - 8 * k));
}
std::uint32_t fixed(double v) {
  return static_cast<std::uint32_t>(std::lround(v * 65536));
}

/// A matrix/TRC ICC v2 profile: D50 primaries (columns) and one gamma.
std::vector<unsigned char> matrix_profile(const double xyz[3][3], double gamma) {
  std::vector<unsigned char> b(128 + 4 + 6 * 12, 0);
  auto sig = [&](std::size_t at, const char* s) { std::memcpy(&b[at], s, 4); };
  put32(b, 8, 0x02100000);
  sig(12, "mntr");
  sig(16, "RGB ");
  sig(20, "XYZ ");
  sig(36, "acsp");
  put32(b, 128, 6);
  const char* names[6] = {"rXYZ", "gXYZ", "bXYZ", "rTRC", "gTRC", "bTRC"};
  std::size_t data = b.size();
  for (int c = 0; c < 3; ++c) {  // XYZ tags
    b.resize(data + 20, 0);
    sig(data, "XYZ ");
    for (int r = 0; r < 3; ++r) put32(b, data + 8 + 4 * r, fixed(xyz[r][c]));
    sig(132 + 12 * c, names[c]);
    put32(b, 132 + 12 * c + 4, static_cast<std::uint32_t>(data));
    put32(b, 132 + 12 * c + 8, 20);
    data += 20;
  }
  b.resize(data + 16, 0);  // one shared gamma curve
  sig(data, "curv");
  put32(b, data + 8, 1);
  const auto g = static_cast<std::uint16_t>(std::lround(gamma * 256));
  b[data + 12] = static_cast<unsigned char>(g >> 8), b[data + 13] = static_cast<unsigned char>(g);
  for (int c = 3; c < 6; ++c) {
    sig(132 + 12 * c, names[c]);
    put32(b, 132 + 12 * c + 4, static_cast<std::uint32_t>(data));
    put32(b, 132 + 12 * c + 8, 14);
  }
  put32(b, 0, static_cast<std::uint32_t>(b.size()));
  return b;
}

// Adobe RGB (1998): its D50-adapted primaries and gamma 563/256 as its profile carries them.
const double kAdobeD50[3][3] = {
    {0.6097, 0.2053, 0.1492}, {0.3111, 0.6257, 0.0632}, {0.0195, 0.0609, 0.7446}};
const double kAdobeGamma = 563.0 / 256;

/// Adobe RGB -> sRGB the other way round (D65 matrices, no Bradford step).
cv::Vec3d adobe_to_srgb(const cv::Vec3d& rgb) {
  const double a2x[3][3] = {
      {0.5767, 0.1856, 0.1882}, {0.2973, 0.6274, 0.0753}, {0.0270, 0.0707, 0.9911}};
  const double x2s[3][3] = {
      {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
  double lin[3], xyz[3], out[3];
  for (int c = 0; c < 3; ++c) lin[c] = std::pow(rgb[c], kAdobeGamma);
  for (int r = 0; r < 3; ++r) xyz[r] = a2x[r][0] * lin[0] + a2x[r][1] * lin[1] + a2x[r][2] * lin[2];
  for (int r = 0; r < 3; ++r) {
    const double l =
        std::clamp(x2s[r][0] * xyz[0] + x2s[r][1] * xyz[1] + x2s[r][2] * xyz[2], 0.0, 1.0);
    out[r] = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
  }
  return {out[0], out[1], out[2]};
}

/// Writes W x H uint16 RGB (fill(x, y) -> R, G, B in [0, 65535]) as TIFF.
template <class F>
void write_tiff16(const std::string& path, int W, int H, F fill, bool tiled,
                  const std::vector<unsigned char>* icc = nullptr) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(W, H, 3, OIIO::TypeDesc::UINT16);
  spec.attribute("compression", "zip");
  if (tiled) spec.tile_width = spec.tile_height = 64;
  if (icc)
    spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, icc->size()), icc->data());
  ASSERT_TRUE(out->open(path, spec));
  if (tiled) {
    std::vector<std::uint16_t> px(static_cast<std::size_t>(W) * H * 3);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const cv::Vec3i v = fill(x, y);
        for (int c = 0; c < 3; ++c) px[(static_cast<std::size_t>(y) * W + x) * 3 + c] = v[c];
      }
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
  } else {
    std::vector<std::uint16_t> row(static_cast<std::size_t>(W) * 3);
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const cv::Vec3i v = fill(x, y);
        for (int c = 0; c < 3; ++c) row[3 * x + c] = static_cast<std::uint16_t>(v[c]);
      }
      ASSERT_TRUE(out->write_scanline(y, 0, OIIO::TypeDesc::UINT16, row.data()));
    }
  }
  ASSERT_TRUE(out->close());
}

cv::Vec3i pattern(int x, int y) {
  return {(x * 613) % 65536, (y * 977) % 65536, ((x + y) * 331) % 65536};
}

TEST(ImageIo, Reads16BitTiffTiledOrNotAs8BitSrgb) {
  for (bool tiled : {false, true}) {
    const std::string path =
        (fs::temp_directory_path() / (tiled ? "inkflow_t16_tiled.tif" : "inkflow_t16.tif"))
            .string();
    write_tiff16(path, 150, 90, pattern, tiled);
    const cv::Mat img = read_image_bgr(path);
    ASSERT_EQ(img.size(), cv::Size(150, 90));
    int worst = 0;
    for (int y = 0; y < 90; ++y)
      for (int x = 0; x < 150; ++x) {
        const cv::Vec3i v = pattern(x, y);
        const cv::Vec3b b = img.at<cv::Vec3b>(y, x);
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(b[2 - c] - static_cast<int>(std::lround(v[c] / 257.0))));
      }
    EXPECT_LE(worst, 1) << (tiled ? "tiled" : "strips");
    fs::remove(path);
  }
}

TEST(ImageIo, ConvertsAnEmbeddedIccProfileToSrgb) {
  const auto icc = matrix_profile(kAdobeD50, kAdobeGamma);
  std::string why;
  const auto parsed = parse_icc_profile(icc, &why);
  ASSERT_TRUE(parsed) << why;
  EXPECT_FALSE(parsed->grey);
  const cv::Vec3d colours[4] = {
      {0.5, 0.5, 0.5}, {0.5, 0.2, 0.1}, {0.2, 0.45, 0.3}, {0.9, 0.8, 0.6}};
  auto fill = [&](int x, int) {
    const cv::Vec3d c = colours[x % 4];
    return cv::Vec3i(static_cast<int>(std::lround(c[0] * 65535)),
                     static_cast<int>(std::lround(c[1] * 65535)),
                     static_cast<int>(std::lround(c[2] * 65535)));
  };
  const std::string path = (fs::temp_directory_path() / "inkflow_adobe.tif").string();
  write_tiff16(path, 8, 4, fill, false, &icc);
  const cv::Mat img = read_image_bgr(path);
  double worst = 0, moved = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Vec3d want = adobe_to_srgb(colours[k]) * 255.0;
    const cv::Vec3b got = img.at<cv::Vec3b>(1, k);
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(got[2 - c] - want[c]));
      moved = std::max(moved, std::abs(colours[k][c] * 255 - want[c]));
    }
  }
  std::printf(
      "Adobe RGB TIFF -> sRGB: worst %.2f levels off the D65 route (the profile moves "
      "colours by up to %.1f levels)\n",
      worst, moved);
  EXPECT_GT(moved, 10.0);  // the profile matters: ignoring it would fail
  EXPECT_LE(worst, 2.0);
  // Mid grey stays grey: Adobe 0.5 is darker than sRGB 0.5 (gamma 2.2 vs the sRGB curve).
  const cv::Vec3b g = img.at<cv::Vec3b>(0, 0);
  EXPECT_EQ(g[0], g[1]);
  EXPECT_EQ(g[1], g[2]);
  fs::remove(path);
  // Profiles inkflow does not convert are refused with a reason.
  std::vector<unsigned char> cmyk = icc;
  std::memcpy(&cmyk[16], "CMYK", 4);
  EXPECT_FALSE(parse_icc_profile(cmyk, &why));
  EXPECT_NE(why.find("CMYK"), std::string::npos);
  EXPECT_FALSE(parse_icc_profile({1, 2, 3}));
}

TEST(ImageIo, PngAndJpegReadAsOpenCvReadsThem) {
  cv::Mat img(60, 80, CV_8UC3);
  cv::randu(img, 0, 255);
  const std::string png = (fs::temp_directory_path() / "inkflow_io.png").string();
  const std::string jpg = (fs::temp_directory_path() / "inkflow_io.jpg").string();
  cv::imwrite(png, img);
  cv::imwrite(jpg, img);
  EXPECT_EQ(cv::norm(read_image_bgr(png), img, cv::NORM_INF), 0);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  EXPECT_LE(cv::norm(read_image_gray(png), grey, cv::NORM_INF), 1);
  // The same JPEG decoder family: within a level or two of OpenCV's.
  cv::Mat d;
  cv::absdiff(read_image_bgr(jpg), cv::imread(jpg), d);
  EXPECT_LT(cv::mean(d)[0], 1.0);
  fs::remove(png);
  fs::remove(jpg);
}

TEST(ImageIo, ACorruptFileIsAnInputErrorNamingIt) {
  const std::string bad = (fs::temp_directory_path() / "inkflow_bad.tif").string();
  std::ofstream(bad) << "II*\\0 not a tiff at all";
  try {
    read_image_bgr(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), bad);
  }
  fs::remove(bad);
  EXPECT_THROW(read_image_bgr("/nonexistent/x.tif"), InputError);
}

TEST(ImageIo, AWideScrollNeedsLittleMoreThanItsEightBitSize) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine change peak memory";
#endif
  // 20000 x 1000, 16-bit: 120 MB as 16-bit RGB, 60 MB as the 8-bit result.
  const int W = 20000, H = 1000;
  const std::string path = (fs::temp_directory_path() / "inkflow_scroll.tif").string();
  write_tiff16(
      path, W, H, [](int x, int y) { return cv::Vec3i(x * 3, y * 60, 30000); }, false);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child's own peak: before and after the read.
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    long grew = -1;
    try {
      const cv::Mat img = read_image_bgr(path);
      getrusage(RUSAGE_SELF, &after);
      if (img.cols == W && img.rows == H) grew = after.ru_maxrss - before.ru_maxrss;  // KiB
    } catch (...) {
    }
    (void)!write(fds[1], &grew, sizeof(grew));
    _exit(0);
  }
  long grew = -1;
  ASSERT_EQ(read(fds[0], &grew, sizeof(grew)), static_cast<ssize_t>(sizeof(grew)));
  waitpid(child, nullptr, 0);
  close(fds[0]);
  close(fds[1]);
  fs::remove(path);
  const double eight_bit_mb = W * H * 3 / 1e6;
  std::printf("20000 x 1000 16-bit TIFF: peak memory grew %.1f MB to read (8-bit size %.1f MB)\n",
              grew * 1024 / 1e6, eight_bit_mb);
  ASSERT_GT(grew, 0);
  EXPECT_LE(grew * 1024 / 1e6, 2 * eight_bit_mb);
}

}  // namespace
}  // namespace inkflow
