// Transferring stroke groups onto blank paper (issue 14, "Measured"): the
// placed groups' ink lands where their re-deformed strokes are, keeps its
// mass relative to the new paper within 15 %, the paper inside Ω takes the
// target's tone within 3 grey, and nothing outside Ω changes.
#include "core/transfer/group_transfer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/animation/background.h"
#include "tests/core/transfer/transfer_fixtures.h"

namespace inkflow {
namespace {

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  g.convertTo(g, CV_64F);
  return g;
}

/// Cool grey paper with the tiles' strokes in blue-black ink.
cv::Mat paint_source(const std::vector<GroupTile>& tiles, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(228, 222, 214));
  for (const auto& t : tiles)
    for (const auto& s : t.strokes)
      for (std::size_t k = 0; k + 1 < s.skeleton.size(); ++k)
        cv::line(img, {cvRound(s.skeleton[k].x), cvRound(s.skeleton[k].y)},
                 {cvRound(s.skeleton[k + 1].x), cvRound(s.skeleton[k + 1].y)},
                 cv::Scalar(96, 84, 76), std::max(1, cvRound(s.width[k] * 0.8)), cv::LINE_AA);
  return img;
}

/// Warm silk, unevenly lit, with grain.
cv::Mat warm_silk(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(150 + x / 20), static_cast<uchar>(178 + y / 30),
                    static_cast<uchar>(204 + x / 50));
  cv::Mat grain(size, CV_8UC3);
  cv::randn(grain, cv::Scalar::all(0), cv::Scalar::all(2));
  cv::add(img, grain, img, cv::noArray(), CV_8UC3);
  return img;
}

TEST(GroupTransfer, CarriesTheInkOntoNewPaperInItsTone) {
  const cv::Size src_size(640, 480), tgt_size(720, 540);
  const std::vector<GroupTile> tiles = test::three_tiles();
  const cv::Mat source = paint_source(tiles, src_size);
  const cv::Mat target = warm_silk(tgt_size);
  Similarity s;
  s.about = tiles[1].centre;
  s.to = {360, 260};
  s.scale = 1.25;
  s.angle_deg = 20;
  Similarity s0 = s;
  s0.about = tiles[0].centre;
  s0.to = {200, 120};
  s0.scale = 0.9;
  s0.angle_deg = -10;
  const std::vector<GroupPlacement> pl{{1, s}, {0, s0}};
  const GroupTransferResult r = transfer_groups(source, tiles, pl, target);
  ASSERT_EQ(r.strokes.size(), tiles[1].strokes.size() + tiles[0].strokes.size());
  // Nothing outside Ω changes.
  cv::Mat d;
  cv::absdiff(r.composite, target, d);
  EXPECT_EQ(cv::norm(d, cv::NORM_INF, r.omega == 0), 0);
  // The ink (20 grey below the target) lies on the transferred strokes.
  const cv::Mat gt = grey(target), gc = grey(r.composite), gs = grey(source);
  const cv::Mat dark = (gt - gc) > 20;
  const cv::Mat on = stroke_mask(r.strokes, tgt_size, 2);
  const double ink_px = cv::countNonZero(dark), ink_on = cv::countNonZero(dark & on);
  // The paper in Ω away from the ink: the target's tone.
  cv::Mat paper = r.omega & ~stroke_mask(r.strokes, tgt_size, 3);
  const double paper_err = cv::mean(cv::abs(gc - gt), paper)[0];
  // Ink mass relative to each paper: sum of (1 - I / paper) over Ω.
  double src_mass = 0, out_mass = 0;
  for (std::size_t k = 0; k < pl.size(); ++k) {
    const GroupTile& t = tiles[pl[k].tile];
    const double paper_src = 0.114 * 228 + 0.587 * 222 + 0.299 * 214;
    double m = 0;
    for (int y = 0; y < t.box.height; ++y)
      for (int x = 0; x < t.box.width; ++x)
        if (t.omega.at<uchar>(y, x))
          m += std::max(0.0, 1 - gs.at<double>(y + t.box.y, x + t.box.x) / paper_src);
    src_mass += m * pl[k].transform.scale * pl[k].transform.scale;
  }
  for (int y = 0; y < tgt_size.height; ++y)
    for (int x = 0; x < tgt_size.width; ++x)
      if (r.omega.at<uchar>(y, x))
        out_mass += std::max(0.0, 1 - gc.at<double>(y, x) / gt.at<double>(y, x));
  std::printf(
      "transfer: %zu strokes, %d unknowns, %d CG iterations; ink pixels %.0f, %.1f %% on the "
      "moved strokes; paper in Ω off the target by %.2f grey; ink mass %.1f vs source %.1f "
      "(scaled) = %.1f %%\n",
      r.strokes.size(), r.blend.unknowns, r.blend.iterations, ink_px, 100 * ink_on / ink_px,
      paper_err, out_mass, src_mass, 100 * out_mass / src_mass);
  EXPECT_GT(ink_px, 500);
  EXPECT_GE(ink_on / ink_px, 0.97);
  EXPECT_LE(paper_err, 3.0);
  EXPECT_NEAR(out_mass / src_mass, 1.0, 0.15);
  // The stroke model moved with the ink: skeleton points in the target frame.
  for (const auto& st : r.strokes)
    for (const Vec2& p : st.skeleton) {
      EXPECT_GE(p.x, 0);
      EXPECT_LT(p.x, tgt_size.width);
    }
}

TEST(GroupTransfer, APlacementOffTheTargetDoesNotFit) {
  const std::vector<GroupTile> tiles = test::three_tiles();
  Similarity s;
  s.about = tiles[0].centre;
  s.to = {10, 100};  // the group is 60 px wide: half of it would leave the image
  EXPECT_FALSE(place_omega(tiles[0], s, {400, 300}).has_value());
  s.to = {200, 150};
  EXPECT_TRUE(place_omega(tiles[0], s, {400, 300}).has_value());
}

// A group whose strokes lie apart (Ω in two pieces, 240 px between them):
// the piece that would land beyond the image's edge refuses the placement
// though the piece inside fits. Until 2026-12-17 only the part of Ω over the
// image was checked, and the sample transfer wrote strokes 17-102 px off
// the target's left edge that its own strokes.json reader then refused.
TEST(GroupTransfer, APieceOfTheGroupBeyondTheEdgeDoesNotFit) {
  const cv::Size size(640, 480);
  const GroupTile tile = make_group_tile(0,
                                         {test::line_stroke({100, 100}, {160, 100}, 4, size),
                                          test::line_stroke({400, 100}, {460, 100}, 4, size)},
                                         size, {1, 0});
  Similarity s;
  s.about = {280, 100};
  s.to = {100, 150};  // the left piece at x -80..-20, the right one at 220..280
  EXPECT_FALSE(place_omega(tile, s, {400, 300}).has_value());
  s.to = {300, 150};  // 120..180, and 420..480 beyond the right edge
  EXPECT_FALSE(place_omega(tile, s, {400, 300}).has_value());
  s.to = {200, 150};  // 20..80 and 320..380: both inside
  const auto om = place_omega(tile, s, {400, 300});
  ASSERT_TRUE(om.has_value());
  EXPECT_GT(cv::countNonZero(om->mask), 2 * 60 * 4);  // both pieces
}

}  // namespace
}  // namespace inkflow
