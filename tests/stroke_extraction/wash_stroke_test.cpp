// Broad wash strokes: one stroke with its real width; a band along the region's
// edge (a bank) stays an obstacle.
#include "stroke_extraction/wash_stroke.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stroke_extraction/extract_strokes.h"

namespace inkflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A soft-edged band on paper: centre y = cy + 6 sin(..), full width (at half
/// density) 36 px in the middle, tapering to nothing over the last 60 px.
struct Band {
  double x0, x1, cy;
  /// Optional neck: between neck_x0 and neck_x1 the band is only neck_width wide.
  double neck_x0 = 0, neck_x1 = 0, neck_width = 0;
  double centre(double x) const { return cy + 6.0 * std::sin(2 * kPi * (x - x0) / (x1 - x0)); }
  double width(double x) const {
    const double e = std::min(x - x0, x1 - x);
    if (x >= neck_x0 && x <= neck_x1) return neck_width;
    return 36.0 * std::clamp(e / 60.0, 0.0, 1.0);
  }
};

/// How the ink varies inside a band: flat, streaks along it (a brush drawn
/// along the water) or texture strokes across it (a rock's cun), 6 px apart.
enum class Grain { kFlat, kStreaks, kAcross };

cv::Mat paint(const std::vector<Band>& bands, cv::Size size, Grain grain = Grain::kFlat) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(205, 225, 235));
  cv::Mat ink = cv::Mat::zeros(size, CV_32F);
  for (const auto& b : bands)
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < size.width; ++x) {
        if (x < b.x0 || x > b.x1) continue;
        const double half = 0.5 * b.width(x);
        if (half <= 0) continue;
        const double d = std::abs(y - b.centre(x));
        // Soft edge: 0.55 inside, falling through half density at |d| = half.
        double a = 0.55 / (1.0 + std::exp((d - half) / 1.5));
        if (grain == Grain::kStreaks) a *= 0.75 + 0.25 * std::sin(2 * kPi * (y - b.centre(x)) / 6);
        if (grain == Grain::kAcross) a *= 0.75 + 0.25 * std::sin(2 * kPi * x / 6);
        ink.at<float>(y, x) = std::max<float>(ink.at<float>(y, x), a);
      }
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      auto& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        p[c] = cv::saturate_cast<uchar>(p[c] * (1.0 - ink.at<float>(y, x)));
    }
  return img;
}

TEST(WashStroke, BroadBandIsOneStrokeWithItsWidth) {
  const Band band{60, 460, 120};
  const cv::Mat img = paint({band}, {520, 240});
  const StrokeSet set = extract_strokes(img, {}, {});
  ASSERT_EQ(set.strokes.size(), 1u);
  EXPECT_TRUE(set.obstacles.empty());
  const SkeletalStroke& s = set.strokes[0];
  EXPECT_GT(s.length, 0.85 * (band.x1 - band.x0));
  double cerr = 0, werr = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.skeleton.size(); ++i) {
    const double x = s.skeleton[i].x;
    if (x < band.x0 + 70 || x > band.x1 - 70) continue;  // the flat middle
    cerr += std::abs(s.skeleton[i].y - band.centre(x));
    werr += std::abs(s.width[i] - band.width(x));
    ++n;
  }
  ASSERT_GT(n, 50);
  EXPECT_LT(cerr / n, 1.5);
  EXPECT_LT(werr / n, 3.0);
}

TEST(WashStroke, BandAlongTheRegionEdgeIsAnObstacle) {
  const Band band{-100, 620, 120};  // runs off both sides of the painting, like a bank
  const cv::Mat img = paint({band}, {520, 240});
  const StrokeSet set = extract_strokes(img, {}, {});
  EXPECT_EQ(set.obstacles.size(), 1u);
  for (const auto& s : set.strokes) EXPECT_LT(s.mean_width, 20.0);
}

// A band whose thick core thins at a neck splits into two blobs, each less
// than streak_elongation (3) times longer than thick. Its ink streaks along it,
// so the two are judged together (issue 11: on Lan Ying's lake a 20-px larger
// rectangle split the widest band so and turned it into a mass).
TEST(WashStroke, AStreakyBandThatThinsAtANeckIsOneWashStroke) {
  Band band{60, 300, 120};
  band.neck_x0 = 165, band.neck_x1 = 195, band.neck_width = 14;
  const cv::Mat img = paint({band}, {360, 240}, Grain::kStreaks);
  const StrokeSet set = extract_strokes(img, {}, {});
  EXPECT_TRUE(set.obstacles.empty());
  EXPECT_EQ(set.params["masses"]["wash_strokes_found"].get<int>(), 1);
  double longest = 0;
  for (const auto& s : set.strokes) longest = std::max(longest, s.length);
  EXPECT_GT(longest, 0.85 * (band.x1 - band.x0));
  // Judged by elongation alone, both halves are masses.
  ExtractOptions plain;
  plain.masses.min_streak = 0;
  EXPECT_EQ(extract_strokes(img, {}, plain).obstacles.size(), 2u);
}

// The same shape drawn with texture strokes across it (a rock's cun) stays two masses.
TEST(WashStroke, TheSameShapeWithStrokesAcrossItStaysAMass) {
  Band band{60, 300, 120};
  band.neck_x0 = 165, band.neck_x1 = 195, band.neck_width = 14;
  const cv::Mat img = paint({band}, {360, 240}, Grain::kAcross);
  const StrokeSet set = extract_strokes(img, {}, {});
  EXPECT_EQ(set.obstacles.size(), 2u);
  EXPECT_EQ(set.params["masses"]["wash_strokes_found"].get<int>(), 0);
}

// A band that comes within a few pixels of the region's edge without
// reaching it is not a bank running off the region.
TEST(WashStroke, ABandNearTheRegionsEdgeIsStillAWashStroke) {
  const Band band{60, 460, 120};
  const cv::Mat img = paint({band}, {520, 240});
  FlowRegions regions;
  regions.rects.push_back({0, 0, 520, 156});  // 8-10 px below the band
  const StrokeSet set = extract_strokes(img, regions, {});
  EXPECT_TRUE(set.obstacles.empty());
  EXPECT_EQ(set.params["masses"]["wash_strokes_found"].get<int>(), 1);
}

/// A rock: a disc of ink with a blotchy texture that runs no one way.
void add_rock(cv::Mat& img, cv::Point centre, int radius) {
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double d = std::hypot(x - centre.x, y - centre.y);
      if (d > radius) continue;
      const double a = 0.6 * (0.7 + 0.3 * std::sin(2 * kPi * x / 9) * std::sin(2 * kPi * y / 9));
      auto& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        p[c] = cv::saturate_cast<uchar>(std::min<double>(p[c], 205 * (1 - a)));
    }
}

// A lake's band laid along a rock's foot joins it in one blob of thick ink;
// the band's streaky part is peeled off as a wash stroke and the rock stays
// a mass (issue 11: on Lan Ying's lake the bands along the rocks' feet were
// part of the rocks, so they and the water under them never moved).
TEST(WashStroke, ABandAlongARocksFootIsPeeledOffTheRock) {
  const Band band{40, 440, 150};
  cv::Mat img = paint({band}, {480, 240}, Grain::kStreaks);
  add_rock(img, {330, 85}, 75);
  const StrokeSet set = extract_strokes(img, {}, {});
  EXPECT_EQ(set.params["masses"]["wash_strokes_found"].get<int>(), 1);
  ASSERT_EQ(set.obstacles.size(), 1u);
  const InkMass& rock = set.obstacles[0];
  EXPECT_LT(rock.bounds.x + rock.bounds.width, 330 + 75 + 8);  // the band's end is not rock
  EXPECT_GT(rock.bounds.x, 330 - 75 - 8);
  double longest = 0;
  for (const auto& s : set.strokes) longest = std::max(longest, s.length);
  EXPECT_GT(longest, 0.7 * (band.x1 - band.x0));
  // Not peeled: one mass holds rock and band.
  ExtractOptions whole;
  whole.masses.peel_streak = 0;
  const StrokeSet joined = extract_strokes(img, {}, whole);
  EXPECT_EQ(joined.params["masses"]["wash_strokes_found"].get<int>(), 0);
  ASSERT_EQ(joined.obstacles.size(), 1u);
  EXPECT_GT(joined.obstacles[0].bounds.width, 300);
  // The rock alone keeps all its ink.
  cv::Mat alone(240, 480, CV_8UC3, cv::Scalar(205, 225, 235));
  add_rock(alone, {330, 85}, 75);
  const StrokeSet r = extract_strokes(alone, {}, {});
  EXPECT_EQ(r.params["masses"]["wash_strokes_found"].get<int>(), 0);
  EXPECT_EQ(r.obstacles.size(), 1u);
}

// A rock drawn in streaky strata has no paper along them: its streaky
// middle is the rock's own, not a band laid along it, and stays in the mass.
TEST(WashStroke, AStreakyStratumInsideARockStaysTheRocks) {
  cv::Mat img(240, 480, CV_8UC3, cv::Scalar(205, 225, 235));
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double d = std::hypot((x - 240) / 160.0, (y - 120) / 95.0);
      if (d > 1) continue;
      // Blotchy rock ink, with a streaky stratum 30 px thick through its middle.
      double a = 0.6 * (0.7 + 0.3 * std::sin(2 * kPi * x / 9) * std::sin(2 * kPi * y / 9));
      if (std::abs(y - 120) <= 15 && std::abs(x - 240) <= 110)
        a = 0.55 * (0.75 + 0.25 * std::sin(2 * kPi * y / 6));
      auto& p = img.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] * (1 - a));
    }
  const StrokeSet set = extract_strokes(img, {}, {});
  EXPECT_EQ(set.params["masses"]["wash_strokes_found"].get<int>(), 0);
  EXPECT_EQ(set.obstacles.size(), 1u);
  // Without asking for paper along it, the stratum is peeled.
  ExtractOptions any;
  any.masses.peel_paper = 0;
  EXPECT_GE(extract_strokes(img, {}, any).params["masses"]["wash_strokes_found"].get<int>(), 1);
}

TEST(WashStroke, FitFollowsTheBand) {
  cv::Mat mask = cv::Mat::zeros(200, 400, CV_8U), density = cv::Mat::zeros(200, 400, CV_32F);
  // A 30-px band tilted by 20 degrees.
  const double a = 20.0 * kPi / 180.0;
  cv::RotatedRect r({200, 100}, {300, 30}, 20.0f);
  cv::Point2f c[4];
  r.points(c);
  std::vector<cv::Point> poly(c, c + 4);
  cv::fillConvexPoly(mask, poly, cv::Scalar(255));
  density.setTo(0.5f, mask);
  const StrokeProfile p = fit_wash_stroke(mask, density);
  ASSERT_GT(p.centre.size(), 100u);
  const Vec2 dir = p.centre.back() - p.centre.front();
  EXPECT_NEAR(std::abs(std::atan2(dir.y, dir.x)), a, 0.02);
  for (std::size_t i = p.width.size() / 4; i < 3 * p.width.size() / 4; ++i)
    EXPECT_NEAR(p.width[i], 30.0, 1.5);
  EXPECT_NEAR(p.ink[p.ink.size() / 2], 0.5, 1e-6);
}

}  // namespace
}  // namespace inkflow
