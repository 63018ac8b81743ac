// The stage cache (issue 13, "Prepared once"): keys follow content, values
// come back as stored, the folder stays under its limit, and off is off.
#include "core/stage_cache.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace inkflow {
namespace {

namespace fs = std::filesystem;

TEST(StageCache, KeysFollowContentAndValuesComeBack) {
  cv::Mat a(40, 60, CV_8UC3);
  cv::randu(a, 0, 255);
  cv::Mat b = a.clone();
  b.at<cv::Vec3b>(39, 59)[2] ^= 1;  // one bit of one pixel
  EXPECT_EQ(CacheKey("s").add(a).name(), CacheKey("s").add(a.clone()).name());
  EXPECT_NE(CacheKey("s").add(a).name(), CacheKey("s").add(b).name());
  EXPECT_NE(CacheKey("s").add(a).name(), CacheKey("t").add(a).name());
  EXPECT_NE(CacheKey("s").add(1.0).name(), CacheKey("s").add(1.0000001).name());
  // A view of a matrix hashes its pixels, not its memory layout.
  cv::Mat big(80, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  a.copyTo(big(cv::Rect(10, 10, 60, 40)));
  EXPECT_EQ(CacheKey("s").add(big(cv::Rect(10, 10, 60, 40))).name(), CacheKey("s").add(a).name());

  StageCache c;
  const CacheKey k = CacheKey("s").add(a);
  c.put(k, a);  // off: nothing
  EXPECT_FALSE(c.get(k));
  const fs::path dir = fs::temp_directory_path() / "inkflow_stage_cache_test";
  fs::remove_all(dir);
  c.enable(dir.string(), 60 * 40 * 3 * 2 + 200);  // room for two
  c.put(k, a);
  c.put_json(CacheKey("j"), {{"x", 1}});
  const auto back = c.get(k);
  ASSERT_TRUE(back);
  EXPECT_EQ(cv::norm(*back, a, cv::NORM_INF), 0);
  EXPECT_EQ((*c.get_json(CacheKey("j")))["x"], 1);
  EXPECT_FALSE(c.get(CacheKey("s").add(b)));
  EXPECT_EQ(c.hits(), 2);
  // Past its limit the least recently used entries go.
  c.put(CacheKey("s").add(b), b);
  c.put(CacheKey("u").add(b), b);
  std::uintmax_t total = 0;
  for (const auto& e : fs::directory_iterator(dir)) total += e.file_size();
  EXPECT_LE(total, 60u * 40 * 3 * 2 + 200);
  EXPECT_TRUE(c.get(CacheKey("u").add(b)));
  // A corrupt entry is a miss, not a crash.
  for (const auto& e : fs::directory_iterator(dir)) fs::resize_file(e.path(), 7);
  EXPECT_FALSE(c.get(CacheKey("u").add(b)));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace inkflow
