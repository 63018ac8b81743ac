// The water's texture carried along the field (issue 11 item 2): frame 0 is
// the painting exactly, the texture travels with the field at its speed,
// nothing outside the water changes, and a loop closes.
#include "core/animation/texture_flow.h"

#include "core/animation/texture_fill.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/random_stream.h"

namespace inkflow {
namespace {

constexpr int kW = 600, kH = 400;

/// Paper with irregular vertical ink lines (so a shift is identifiable).
cv::Mat ripples() {
  cv::Mat img(kH, kW, CV_8UC3, cv::Scalar(200, 215, 225));
  RandomStream rng(stream_key(3, 1));
  for (int x = 10; x < kW - 10; x += 7 + rng.integer(0, 9))
    cv::line(img, {x, 0}, {x, kH - 1}, cv::Scalar(120, 130, 140), 1 + rng.integer(0, 1));
  return img;
}

cv::Mat water_domain() {
  cv::Mat d = cv::Mat::zeros(kH, kW, CV_8U);
  d(cv::Rect(50, 50, 500, 300)).setTo(255);
  return d;
}

FlowGrid uniform(double u) {
  FlowGrid f(32, 32, {0, 0, kW, kH});
  for (std::size_t c = 0; c < f.size(); ++c) f.u[c] = static_cast<float>(u);
  return f;
}

/// Column darkness (255 - grey) averaged over rows 150..250 of x in [a, b).
std::vector<double> profile(const cv::Mat& img, int a, int b) {
  cv::Mat g;
  cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
  std::vector<double> p;
  for (int x = a; x < b; ++x) p.push_back(255 - cv::mean(g(cv::Rect(x, 150, 1, 100)))[0]);
  return p;
}

TEST(TextureFlow, FrameZeroIsThePaintingAndTheTextureTravelsWithTheField) {
  const cv::Mat painting = ripples(), domain = water_domain();
  TextureFlowOptions o;
  o.period = 150;
  const TextureFlow tf(painting, domain, uniform(0.5), 0, o);
  cv::Mat f0 = painting.clone();
  tf.apply(0, f0);
  cv::Mat d;
  cv::absdiff(f0, painting, d);
  EXPECT_EQ(cv::countNonZero(d.reshape(1)), 0);
  // At frame 20 the main phase (weight 0.73) has travelled 20 frames * 0.5 px.
  cv::Mat f20 = painting.clone();
  tf.apply(20, f20);
  const std::vector<double> moved = profile(f20, 200, 400);
  int best = 0;
  double best_score = -1e30;
  for (int shift = -30; shift <= 30; ++shift) {
    const std::vector<double> ref = profile(painting, 200 - shift, 400 - shift);
    double score = 0;
    for (std::size_t k = 0; k < ref.size(); ++k) score += moved[k] * ref[k];
    if (score > best_score) best_score = score, best = shift;
  }
  std::printf("texture flow: frame 20 matches the painting shifted by %d px (expected 10)\n", best);
  EXPECT_NEAR(best, 10, 1);
  // Nothing outside the water changes.
  cv::absdiff(f20, painting, d);
  cv::Mat outside;
  cv::extractChannel(d, outside, 0);
  outside.setTo(0, domain);
  EXPECT_EQ(cv::countNonZero(outside), 0);
  EXPECT_GT(cv::countNonZero(d.reshape(1)), 1000);  // it does move
}

TEST(TextureFlow, ALoopClosesOnAWholeNumberOfPeriods) {
  const cv::Mat painting = ripples(), domain = water_domain();
  TextureFlowOptions o;
  o.period = 150;
  const TextureFlow tf(painting, domain, uniform(0.5), 400, o);  // 400 / 150: 3 periods of 133.3
  EXPECT_NEAR(tf.period(), 400.0 / 3, 1e-9);
  cv::Mat a = painting.clone(), b = painting.clone();
  tf.apply(0, a);
  tf.apply(400, b);
  cv::Mat d;
  cv::absdiff(a, b, d);
  double worst = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &worst);
  EXPECT_LE(worst, 1.0);
}

/// Silk grain (isotropic noise) with, when dashes > 0, a faint net of short
/// 1-px dashes 6-12 px long, 14 grey dark, at angles within spread_deg of
/// the x axis: a ripple net too faint and short to be split into strokes.
cv::Mat faint_net(int dashes, double spread_deg) {
  cv::Mat noise(kH, kW, CV_32F);
  RandomStream rng(stream_key(5, 2));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) noise.at<float>(y, x) = static_cast<float>(rng.normal(0, 8));
  cv::GaussianBlur(noise, noise, {0, 0}, 0.8);
  cv::Mat grey(kH, kW, CV_32F, cv::Scalar(180));
  grey += noise;
  for (int k = 0; k < dashes; ++k) {
    const double a = rng.uniform(-spread_deg, spread_deg) * CV_PI / 180, len = rng.uniform(6, 12);
    const cv::Point2d c(rng.uniform(0, kW), rng.uniform(0, kH)), d(std::cos(a), std::sin(a));
    cv::line(grey, c - d * (len / 2), c + d * (len / 2), cv::Scalar(-14), 1, cv::LINE_AA, 0);
  }
  cv::Mat g8, out;
  grey.convertTo(g8, CV_8U);
  cv::cvtColor(g8, out, cv::COLOR_GRAY2BGR);
  return out;
}

TEST(NetStructure, AFaintNetAlongTheFlowIsToldFromIsotropicGrain) {
  const cv::Mat water = water_domain(), ink = cv::Mat::zeros(kH, kW, CV_8U);
  const TextureFlowOptions o;
  auto measure = [&](const cv::Mat& painting, Vec2 direction, bool perpendicular) {
    return net_structure(painting, water, ink, direction, perpendicular, o.net_sigma,
                         o.shore_margin)
        .mean;
  };
  const cv::Mat net = faint_net(6000, 12), grain = faint_net(0, 0), marks = faint_net(6000, 90);
  const double along = measure(net, {1, 0}, false), across = measure(net, {0, 1}, false);
  const double told_across = measure(net, {0, 1}, true);
  const double bare = measure(grain, {1, 0}, false), rough = measure(marks, {1, 0}, false);
  std::printf(
      "net along the flow %.3f, across it %.3f (painted across: %.3f); grain %.3f; "
      "marks at all angles %.3f\n",
      along, across, told_across, bare, rough);
  EXPECT_GE(along, o.net_structure + 0.1);
  EXPECT_GE(told_across, o.net_structure + 0.1);
  EXPECT_LE(across, -o.net_structure);
  EXPECT_LT(std::abs(bare), o.net_structure - 0.1);
  EXPECT_LT(std::abs(rough), o.net_structure - 0.1);
  // The paper it is measured on: the water less ink (grown 2 px) and less
  // shore_margin round the land.
  cv::Mat some_ink = ink.clone();
  some_ink(cv::Rect(100, 100, 50, 50)).setTo(255);
  const NetStructure n =
      net_structure(net, water, some_ink, {1, 0}, false, o.net_sigma, o.shore_margin);
  EXPECT_EQ(n.paper.at<uchar>(125, 125), 0);
  EXPECT_EQ(n.paper.at<uchar>(125, 151), 0);  // within 2 px of the ink
  EXPECT_EQ(n.paper.at<uchar>(125, 153), 255);
  EXPECT_EQ(n.paper.at<uchar>(55, 300), 0);  // within shore_margin of the land
  EXPECT_EQ(n.paper.at<uchar>(200, 300), 255);
}

/// The net's local measure by the direct Gaussian of sigma px (what
/// local_net_structure stands for); den: the paper's blur, out.
cv::Mat direct_local_measure(const NetStructure& n, double sigma, cv::Mat& den) {
  cv::Mat paper, num, direct;
  n.paper.convertTo(paper, CV_32F, 1.0 / 255);
  cv::GaussianBlur(n.structure.mul(paper), num, {0, 0}, sigma);
  cv::GaussianBlur(paper, den, {0, 0}, sigma);
  cv::divide(num, cv::max(den, 1e-3), direct);
  return direct;
}

// The net's local measure (a wide Gaussian over the paper, taken on a
// coarser grid) against the direct blur it stands for: within 0.01 wherever
// a tenth of the kernel's weight or more is paper.
TEST(NetStructure, TheLocalMeasureIsTheWideBlursRatio) {
  NetStructure n;
  n.structure.create(kH, kW, CV_32F);
  cv::randu(n.structure, -1.0, 1.0);
  cv::GaussianBlur(n.structure, n.structure, {0, 0}, 3);
  n.structure *= 4;  // grain, and a net along the flow on the left, across it on the right
  n.structure(cv::Rect(0, 0, 300, kH)) += 0.7;
  n.structure(cv::Rect(300, 0, kW - 300, kH)) -= 0.4;
  n.paper = cv::Mat::zeros(kH, kW, CV_8U);
  cv::circle(n.paper, {200, 200}, 150, cv::Scalar(255), cv::FILLED);
  n.paper(cv::Rect(380, 40, 200, 300)).setTo(255);
  n.paper(cv::Rect(120, 180, 60, 40)).setTo(0);  // a rock in it
  for (const double sigma : {20.0, 60.0}) {
    const cv::Mat local = local_net_structure(n, sigma);
    cv::Mat den;
    const cv::Mat direct = direct_local_measure(n, sigma, den);
    double worst = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (den.at<float>(y, x) >= 0.1)
          worst = std::max(worst, std::abs(double(local.at<float>(y, x) - direct.at<float>(y, x))));
    double lo = 0, hi = 0;
    cv::minMaxLoc(direct, &lo, &hi, nullptr, nullptr, den >= 0.1);
    std::printf("sigma %g: largest difference %.4f (the direct measure spans %.3f to %.3f)\n",
                sigma, worst, lo, hi);
    EXPECT_LE(worst, 0.01) << sigma;
  }
}

// A fine scan's water is a part of it: the along-flow structure is measured
// within its blurs' reach of the water's paper only. On that paper it is the
// whole painting's to the bit, and so is its mean; the local measure is the
// direct wide blur's ratio there and 0 far from the paper.
TEST(NetStructure, SmallWaterInABigScanIsMeasuredAsInTheWholeScan) {
  const int W = 1500, H = 1100;
  cv::Mat noise(H, W, CV_32F);
  RandomStream rng(stream_key(5, 7));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) noise.at<float>(y, x) = static_cast<float>(rng.normal(0, 10));
  cv::GaussianBlur(noise, noise, {3, 1}, 0);  // grain streaked along x
  cv::Mat g8, painting;
  cv::Mat(noise + 170).convertTo(g8, CV_8U);
  cv::cvtColor(g8, painting, cv::COLOR_GRAY2BGR);
  cv::Mat water = cv::Mat::zeros(H, W, CV_8U), ink = cv::Mat::zeros(H, W, CV_8U);
  water(cv::Rect(610, 470, 300, 160)).setTo(255);
  const TextureFlowOptions o;
  const NetStructure n = net_structure(painting, water, ink, {1, 0}, false, o.net_sigma, 12);
  const cv::Mat whole = along_flow_structure(painting, {1, 0}, false, o.net_sigma);
  ASSERT_GT(cv::countNonZero(n.paper), 10000);
  {  // the paper as the whole painting's masks make it
    cv::Mat near_land;
    cv::dilate(~water, near_land, cv::getStructuringElement(cv::MORPH_ELLIPSE, {25, 25}));
    EXPECT_EQ(cv::countNonZero(n.paper != (water & ~near_land)), 0);
  }
  cv::Mat diff;
  cv::absdiff(n.structure, whole, diff);
  double worst = 0;
  cv::minMaxLoc(diff, nullptr, &worst, nullptr, nullptr, n.paper);
  EXPECT_EQ(worst, 0.0);
  EXPECT_NEAR(n.mean, cv::mean(whole, n.paper)[0], 1e-9);
  EXPECT_GT(n.mean, 0.1);  // the streaked grain reads along the flow
  for (const double sigma : {20.0, 60.0}) {
    const cv::Mat local = local_net_structure(n, sigma);
    cv::Mat den;
    const cv::Mat direct = direct_local_measure(n, sigma, den);
    double off = 0;
    cv::Mat d;
    cv::absdiff(local, direct, d);
    cv::minMaxLoc(d, nullptr, &off, nullptr, nullptr, den >= 0.1);
    EXPECT_LE(off, 0.01) << sigma;
    // Beyond 5 sigma of the paper no paper is within reach: 0.
    EXPECT_EQ(local.at<float>(470 - static_cast<int>(5 * sigma) - 2, 700), 0.f) << sigma;
    EXPECT_EQ(local.at<float>(H - 1, W - 1), 0.f) << sigma;
  }
}

}  // namespace
}  // namespace inkflow

namespace inkflow {
namespace {

// Land that is a small part of a big scan is looked at within twice the
// margin round it: the same as a tight image round it (away from that
// image's edges), all off the shore farther out, and a small piece
// touching the scan's edge is a shore (24 px), not an island (12 px).
TEST(OffTheShore, SmallLandInABigScanIsTheSameAsInATightImage) {
  const int W = 1600, H = 1200;
  cv::Mat water(H, W, CV_8U, cv::Scalar(255));
  water(cv::Rect(700, 500, 160, 40)).setTo(0);  // a spit
  cv::circle(water, {800, 600}, 30, cv::Scalar(0), cv::FILLED);
  water(cv::Rect(300, 0, 10, 10)).setTo(0);  // a small piece at the top edge
  const TextureFlowOptions o;
  const cv::Mat off = off_the_shore(water, o);
  // A tight image round the spit (room 2 x 48 + 4 would reach past its edges: the whole image).
  const cv::Rect tight(600, 400, 360, 330);
  const cv::Mat ref = off_the_shore(water(tight).clone(), o);
  const int r = static_cast<int>(std::ceil(2 * o.shore_margin));
  const cv::Rect inner(r, r, tight.width - 2 * r, tight.height - 2 * r);
  EXPECT_EQ(cv::countNonZero(off(tight)(inner) != ref(inner)), 0);
  EXPECT_EQ(off.at<uchar>(100, 1400), 255);
  EXPECT_EQ(off.at<uchar>(500 - 23, 780), 0);
  EXPECT_EQ(off.at<uchar>(500 - 26, 780), 255);
  // The edge piece (100 px^2, under pi x 24^2) runs on past the frame: a shore.
  EXPECT_EQ(off.at<uchar>(10 + 18, 305), 0);
  EXPECT_EQ(off.at<uchar>(10 + 27, 305), 255);
}

// The texture keeps off the shore (shore_margin 24 px), less in a narrow
// river (at most shore_share of its half-width) and round an island (a boat,
// island_margin 12 px); the frame's edge is no shore.
TEST(OffTheShore, AShoreAnIslandAndANarrowRiver) {
  cv::Mat water(kH, kW, CV_8U, cv::Scalar(255));
  water(cv::Rect(0, 0, kW, 100)).setTo(0);        // a bank along the top, y < 100
  water(cv::Rect(0, 300, kW, 100)).setTo(0);      // land below y = 300 ...
  water(cv::Rect(400, 300, 20, 100)).setTo(255);  // ... cut by a river 20 px wide
  water(cv::Rect(200, 198, 30, 6)).setTo(0);      // a boat in the lake
  const TextureFlowOptions o;
  ASSERT_EQ(o.shore_margin, 24);
  const cv::Mat off = off_the_shore(water, o);
  auto at = [&](int x, int y) { return off.at<uchar>(y, x) != 0; };
  // The bank: still up to 24 px off it, moving beyond.
  EXPECT_FALSE(at(100, 100 + 23));
  EXPECT_TRUE(at(100, 100 + 26));
  EXPECT_FALSE(at(100, 300 - 23));
  EXPECT_TRUE(at(100, 300 - 26));
  // The boat: a 12 px ring, not 24.
  EXPECT_FALSE(at(215, 198 - 11));
  EXPECT_TRUE(at(215, 198 - 14));
  EXPECT_FALSE(at(230 + 11, 200));
  EXPECT_TRUE(at(230 + 14, 200));
  // The river (half-width 10): its middle moves, its banks stay.
  EXPECT_TRUE(at(410, 360));
  EXPECT_FALSE(at(401, 360));
  EXPECT_FALSE(at(418, 360));
  // The frame's edge is not land: the lake moves up to it.
  EXPECT_TRUE(at(0, 200));
  EXPECT_TRUE(at(kW - 1, 200));
  // Land itself never moves.
  EXPECT_FALSE(at(100, 50));
  EXPECT_FALSE(at(215, 200));
  // 0 turns it off.
  TextureFlowOptions none;
  none.shore_margin = 0;
  EXPECT_EQ(cv::countNonZero(off_the_shore(water, none)), kW * kH);
}

TEST(PiecesOfOneTint, APieceUnderAnotherWashStaysStill) {
  // Silk (BGR 110,135,130) with grain; four pieces of the domain: the lake
  // (largest), a darker piece of the same silk (ripples darken it: a*b* 3.2
  // off), and two under an ochre wash, a*b* 4.1 and 7.1 from the lake's.
  cv::Mat painting(kH, kW, CV_8UC3, cv::Scalar(110, 135, 130));
  cv::Mat domain = cv::Mat::zeros(kH, kW, CV_8U);
  const cv::Rect lake(20, 20, 300, 300), dark(350, 20, 100, 100), pale_ochre(350, 200, 100, 80),
      ochre(480, 200, 100, 150);
  painting(dark).setTo(cv::Scalar(77, 95, 91));
  painting(pale_ochre).setTo(cv::Scalar(104, 135, 135));
  painting(ochre).setTo(cv::Scalar(98, 134, 138));
  cv::Mat grain(painting.size(), CV_8UC3);
  cv::randn(grain, cv::Scalar::all(0), cv::Scalar::all(4));
  painting += grain;
  for (const cv::Rect& r : {lake, dark, pale_ochre, ochre}) domain(r).setTo(255);
  const cv::Mat kept = pieces_of_one_tint(painting, domain, 5.0);
  EXPECT_EQ(cv::countNonZero(kept(lake)), lake.area());
  EXPECT_EQ(cv::countNonZero(kept(dark)), dark.area());
  EXPECT_EQ(cv::countNonZero(kept(pale_ochre)), pale_ochre.area());
  EXPECT_EQ(cv::countNonZero(kept(ochre)), 0);
  EXPECT_EQ(cv::countNonZero(kept), lake.area() + dark.area() + pale_ochre.area());
  // Tighter, the paler wash goes too; the largest piece always stays.
  const cv::Mat tight = pieces_of_one_tint(painting, domain, 3.8);
  EXPECT_EQ(cv::countNonZero(tight(pale_ochre)), 0);
  EXPECT_EQ(cv::countNonZero(tight(dark)), dark.area());
  // One piece is kept whatever its colour.
  cv::Mat one = cv::Mat::zeros(kH, kW, CV_8U);
  one(ochre).setTo(255);
  EXPECT_EQ(cv::countNonZero(pieces_of_one_tint(painting, one, 0.5)), ochre.area());
}

/// Grained paper (200 grey, grain sigma grey, seeded) with horizontal
/// strokes width px wide, soft-edged, every spacing px, darkening the paper
/// by the fraction dark: the painting (CV_8UC3), the strokes' weight (CV_32F
/// in [0, 1]) and their ink (weight > 0.2).
struct GrainedPaper {
  cv::Mat painting, strokes, ink;
};
GrainedPaper grained_paper(int seed, double sigma, int spacing, int width, double dark) {
  cv::Mat grey(160, 240, CV_32F);
  cv::RNG rng(seed);
  rng.fill(grey, cv::RNG::NORMAL, 200, sigma);
  GrainedPaper g;
  g.strokes = cv::Mat(grey.size(), CV_32F, cv::Scalar(0));
  for (int y = 20; y < 150; y += spacing)
    cv::line(g.strokes, {10, y}, {230, y}, cv::Scalar(1), width);
  cv::GaussianBlur(g.strokes, g.strokes, {0, 0}, 1.0);
  grey = grey.mul(1 - dark * g.strokes);
  cv::Mat g8;
  grey.convertTo(g8, CV_8U);
  cv::cvtColor(g8, g.painting, cv::COLOR_GRAY2BGR);
  g.ink = g.strokes > 0.2;
  return g;
}

TEST(TextureFill, AStrokesHoleTakesThePapersToneNotAPaleRim) {
  // Grained paper (200 grey, sigma 4, seeded) with dark strokes 4 px wide
  // and soft edges every 14 px: the paper beside each reads brighter than
  // the paper after a plain low-pass, and copied into a hole that grain left
  // a pale rim where a stroke had been.
  const GrainedPaper g = grained_paper(7, 4, 14, 4, 0.7);
  const cv::Mat &painting = g.painting, &ink = g.ink, &strokes = g.strokes;
  cv::Mat g8;
  cv::cvtColor(painting, g8, cv::COLOR_BGR2GRAY);
  // The hole: one stroke (the fourth) and its soft edge.
  cv::Mat hole(painting.size(), CV_8U, cv::Scalar(0));
  cv::line(hole, {10, 62}, {230, 62}, cv::Scalar(255), 8);
  const cv::Mat filled = texture_fill(painting, hole, ink);
  cv::Mat fg;
  cv::cvtColor(filled, fg, cv::COLOR_BGR2GRAY);
  // The paper's own level: between strokes, away from them.
  const cv::Mat paper = (cv::Mat(strokes < 0.02) & ~hole);
  const double paper_mean = cv::mean(g8, paper)[0];
  cv::Mat inner;
  cv::erode(hole, inner, cv::getStructuringElement(cv::MORPH_RECT, {1, 3}));
  const double hole_mean = cv::mean(fg, inner)[0];
  std::printf("paper %.1f grey, filled hole %.1f grey\n", paper_mean, hole_mean);
  EXPECT_NEAR(hole_mean, paper_mean, 3.0);
  // Its grain is kept (the standard deviation after a low-pass).
  EXPECT_GT(texture_energy(filled, inner), 0.6 * texture_energy(painting, paper));
}

// The copied grain is as strong as the paper's round the hole (issue 11
// item 4: 80-120 %), also where faint ink was lifted: the fill never goes
// darker than the painting, which took the copy's dark half there.
TEST(TextureFill, TheHolesGrainMatchesThePaperRoundIt) {
  const GrainedPaper g = grained_paper(11, 5, 16, 6, 0.03);  // faint ink: 6 grey
  const cv::Mat &painting = g.painting, &ink = g.ink;
  cv::Mat hole(painting.size(), CV_8U, cv::Scalar(0));
  for (int y = 52; y < 120; y += 16) cv::line(hole, {10, y}, {230, y}, cv::Scalar(255), 8);
  cv::Mat ring, inner;
  cv::dilate(hole, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, {17, 17}));
  cv::dilate(hole, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  ring &= ~inner & ~ink;
  const double paper = texture_energy(painting, ring);
  const double matched = texture_energy(texture_fill(painting, hole, ink), hole);
  TextureFillOptions as_copied;
  as_copied.max_grain_gain = 1;
  const double copied = texture_energy(texture_fill(painting, hole, ink, as_copied), hole);
  std::printf("grain: paper %.2f, hole %.2f (%.2f as copied)\n", paper, matched, copied);
  EXPECT_NEAR(matched / paper, 1.0, 0.1);
  EXPECT_LT(copied / paper, 0.9);
}

}  // namespace
}  // namespace inkflow
