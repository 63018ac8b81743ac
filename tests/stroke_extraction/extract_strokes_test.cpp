// Extraction scored against the synthetic generator's truth (issue #2, Sec. 4).
#include "stroke_extraction/extract_strokes.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/error.h"
#include "core/polygon_mask.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/skeleton_graph.h"
#include "tests/stroke_extraction/extraction_scoring.h"

namespace inkflow {
namespace {

using testing::ExtractionScore;
using testing::score_extraction;

ExtractionScore run(const SynthOptions& o) {
  const auto p = generate_synthetic_painting(o);
  const StrokeSet set = extract_strokes(p.image, {}, {});
  return score_extraction(p.truth.strokes, set.strokes);
}

// A plain Otsu threshold + thinning baseline: the thinned skeleton cut at its
// junction pixels, each piece a stroke, widths from the distance transform.
std::vector<SkeletalStroke> otsu_baseline(const cv::Mat& image) {
  cv::Mat grey, mask, skel, dist;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
  cv::ximgproc::thinning(mask, skel);
  cv::Mat pieces = skel.clone();
  for (int y = 1; y + 1 < skel.rows; ++y)
    for (int x = 1; x + 1 < skel.cols; ++x)
      if (skel.at<uchar>(y, x) && cv::countNonZero(skel(cv::Rect(x - 1, y - 1, 3, 3))) > 3)
        pieces.at<uchar>(y, x) = 0;
  cv::Mat labels;
  const int n = cv::connectedComponents(pieces, labels, 8, CV_32S);
  std::vector<SkeletalStroke> out(n);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      out[l].skeleton.push_back({static_cast<double>(x), static_cast<double>(y)});
      out[l].width.push_back(2.0 * dist.at<float>(y, x));
    }
  std::vector<SkeletalStroke> kept;
  for (auto& s : out) {
    if (s.skeleton.size() < 8) continue;
    // Order the piece's pixels along its principal axis.
    const BSpline axis = fit_line(s.skeleton);
    const Vec2 d = normalized(axis.control_points[1] - axis.control_points[0]);
    std::vector<std::size_t> idx(s.skeleton.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      return dot(s.skeleton[a], d) < dot(s.skeleton[b], d);
    });
    SkeletalStroke o;
    for (auto i : idx) {
      o.skeleton.push_back(s.skeleton[i]);
      o.width.push_back(s.width[i]);
    }
    kept.push_back(o);
  }
  return kept;
}

TEST(ExtractStrokes, CleanPaintingsF1AtLeast097) {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    SynthOptions o;
    o.seed = seed;
    const auto s = run(o);
    EXPECT_GE(s.f1, 0.97) << "seed " << seed << " P " << s.precision << " R " << s.recall;
    EXPECT_LE(s.centreline_error, 1.0) << "seed " << seed;
    EXPECT_LE(s.width_error, 1.0) << "seed " << seed;
  }
}

TEST(ExtractStrokes, DenseAgedPaintingsF1AtLeast090AndBeatOtsu) {
  double f1 = 0, base = 0, cl = 0, w = 0;
  const std::vector<std::uint64_t> seeds{21, 22, 23, 24, 25, 26};
  for (auto seed : seeds) {
    const auto p = generate_synthetic_painting(SynthOptions::dense_aged(seed));
    const StrokeSet set = extract_strokes(p.image, {}, {});
    const auto s = score_extraction(p.truth.strokes, set.strokes);
    const auto b = score_extraction(p.truth.strokes, otsu_baseline(p.image));
    EXPECT_GE(s.f1, 0.8) << "seed " << seed;
    std::printf("seed %d: F1 %.3f (precision %.3f, recall %.3f)\n", static_cast<int>(seed), s.f1,
                s.precision, s.recall);
    f1 += s.f1;
    base += b.f1;
    cl += s.centreline_error;
    w += s.width_error;
  }
  const double n = static_cast<double>(seeds.size());
  EXPECT_GE(f1 / n, 0.90);
  EXPECT_GE(f1 / n - base / n, 0.15) << "baseline F1 " << base / n;
  EXPECT_LE(cl / n, 1.0);
  EXPECT_LE(w / n, 1.0);
  std::printf("dense+aged: mean F1 %.3f (Otsu baseline %.3f), centreline %.3f px, width %.3f px\n",
              f1 / n, base / n, cl / n, w / n);
}

TEST(ExtractStrokes, RocksAndBanksAreObstaclesNotStrokes) {
  SynthOptions o;
  o.seed = 31;
  o.rocks = 3;
  const auto p = generate_synthetic_painting(o);
  const StrokeSet set = extract_strokes(p.image, {}, {});
  // Every stroke point lies off the obstacles.
  int inside = 0, total = 0;
  for (const auto& s : set.strokes)
    for (const auto& q : s.skeleton) {
      ++total;
      inside += p.obstacle_mask.at<uchar>(cvRound(q.y), cvRound(q.x)) != 0;
    }
  EXPECT_EQ(inside, 0) << "of " << total;
  // Every true obstacle is found: most of its area is covered by an obstacle candidate.
  cv::Mat found = cv::Mat::zeros(p.image.size(), CV_8U);
  for (const auto& m : set.obstacles) fill_polygon(found, m.outline);
  for (const auto& ob : p.truth.obstacles) {
    const cv::Mat truth = polygon_mask(ob.outline, p.image.size());
    const double area = cv::countNonZero(truth);
    const double hit = cv::countNonZero(truth & found);
    EXPECT_GT(hit / area, 0.85) << ob.kind;
  }
  EXPECT_LE(set.obstacles.size(), p.truth.obstacles.size() + 1);
}

/// How far, on average, the found obstacles reach past the painted ones:
/// (pixels found but not painted - pixels painted but not found) / the
/// painted outline's length, px (positive = too large).
double mean_outward_offset(const StrokeSet& set, const cv::Mat& painted) {
  cv::Mat found = cv::Mat::zeros(painted.size(), CV_8U);
  for (const auto& m : set.obstacles) fill_polygon(found, m.outline);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(painted.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double length = 0;
  for (const auto& c : contours) length += cv::arcLength(c, true);
  const double extra = cv::countNonZero(found & ~painted),
               missed = cv::countNonZero(painted & ~found);
  return length > 0 ? (extra - missed) / length : 0;
}

TEST(ExtractStrokes, ARocksOutlineLiesOnItsPaintedEdge) {
  // The segmentation's low threshold takes a rock's soft fringe in; the
  // outline is trimmed to where its ink covers half the paper, so the field
  // does not stop short of the water beside it.
  double trimmed = 0, fringe = 0;
  const std::vector<std::uint64_t> seeds{31, 32, 33};
  for (auto seed : seeds) {
    for (bool aged : {false, true}) {
      SynthOptions o = aged ? SynthOptions::dense_aged(seed) : SynthOptions{};
      o.seed = seed;
      o.rocks = 3;
      const auto p = generate_synthetic_painting(o);
      ExtractOptions with, without;
      without.masses.edge_fraction = 0;
      const double a = mean_outward_offset(extract_strokes(p.image, {}, with), p.obstacle_mask);
      const double b = mean_outward_offset(extract_strokes(p.image, {}, without), p.obstacle_mask);
      std::printf("seed %d%s: obstacles reach %.2f px past the painted edge (%.2f untrimmed)\n",
                  static_cast<int>(seed), aged ? " aged" : "", a, b);
      trimmed += std::abs(a) / (2.0 * seeds.size());
      fringe += b / (2.0 * seeds.size());
    }
  }
  std::printf("mean |offset| %.2f px trimmed, mean offset %.2f px untrimmed\n", trimmed, fringe);
  EXPECT_LE(trimmed, 0.25);
  EXPECT_GE(fringe, trimmed + 0.3);
}

// extraction.scale: a scan at k times the resolution the lengths suit is
// extracted with every length times k (areas times k^2), and the strokes
// file records the options as given.
TEST(ExtractStrokes, ScaleMultipliesEveryLengthAndIsRecordedAsGiven) {
  ExtractOptions o;
  o.scale = 2;
  const ExtractOptions e = o.effective();
  EXPECT_DOUBLE_EQ(e.scale, 1);
  EXPECT_DOUBLE_EQ(e.masses.max_stroke_width, 2 * o.masses.max_stroke_width);
  EXPECT_DOUBLE_EQ(e.masses.min_mass_area, 4 * o.masses.min_mass_area);
  EXPECT_DOUBLE_EQ(e.water.side_distance, 2 * o.water.side_distance);
  EXPECT_DOUBLE_EQ(e.water.mask.clutter_radius, 2 * o.water.mask.clutter_radius);
  EXPECT_DOUBLE_EQ(e.min_stroke_length, 2 * o.min_stroke_length);
  EXPECT_DOUBLE_EQ(e.water.mask.clutter_threshold, o.water.mask.clutter_threshold);
  EXPECT_DOUBLE_EQ(e.water.family_deg, o.water.family_deg);
  // The synthetic painting scanned at twice its size.
  SynthOptions so;
  so.seed = 11;
  const auto p = generate_synthetic_painting(so);
  cv::Mat big;
  cv::resize(p.image, big, {}, 2, 2, cv::INTER_CUBIC);
  std::vector<SynthStroke> truth = p.truth.strokes;
  for (auto& t : truth) {
    for (Vec2& q : t.centreline) q = q * 2.0;
    for (double& w : t.width) w *= 2;
  }
  const StrokeSet at_one = extract_strokes(big, {}, {}), at_two = extract_strokes(big, {}, o);
  const ExtractionScore one = score_extraction(truth, at_one.strokes);
  const ExtractionScore two = score_extraction(truth, at_two.strokes);
  std::printf("synthetic seed 11 at 2x: F1 %.3f with scale 1, %.3f with scale 2\n", one.f1, two.f1);
  EXPECT_GE(two.f1, 0.9);
  EXPECT_DOUBLE_EQ(at_two.params["scale"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(at_two.params["masses"]["max_stroke_width"].get<double>(),
                   o.masses.max_stroke_width);
}

TEST(ExtractStrokes, RegionsLimitTheStrokes) {
  SynthOptions o;
  o.seed = 41;
  const auto p = generate_synthetic_painting(o);
  FlowRegions r;
  r.rects.push_back({100, 100, 300, 200});
  const StrokeSet set = extract_strokes(p.image, r, {});
  ASSERT_FALSE(set.strokes.empty());
  for (const auto& s : set.strokes)
    for (const auto& q : s.skeleton) {
      EXPECT_GE(q.x, 99.0);
      EXPECT_LE(q.x, 400.0);
      EXPECT_GE(q.y, 99.0);
      EXPECT_LE(q.y, 300.0);
    }
  EXPECT_EQ(set.regions.size(), 1u);
}

TEST(ExtractStrokes, BadRegionsAreInputErrors) {
  const cv::Mat img(100, 100, CV_8UC3, cv::Scalar(230, 230, 230));
  FlowRegions off;
  off.rects.push_back({50, 50, 80, 10});
  EXPECT_THROW(extract_strokes(img, off, {}), InputError);
  FlowRegions empty;
  empty.rects.push_back({10, 10, 0, 5});
  EXPECT_THROW(extract_strokes(img, empty, {}), InputError);
  FlowRegions bowtie;
  bowtie.polygons.push_back({{0, 0}, {50, 50}, {50, 0}, {0, 50}});
  EXPECT_THROW(extract_strokes(img, bowtie, {}), InputError);
}

TEST(ExtractStrokes, StrokeModelIsComplete) {
  SynthOptions o;
  o.seed = 51;
  const auto p = generate_synthetic_painting(o);
  ExtractOptions eo;
  const StrokeSet set = extract_strokes(p.image, {}, eo);
  ASSERT_GT(set.strokes.size(), 10u);
  for (const auto& s : set.strokes) {
    ASSERT_EQ(s.width.size(), s.skeleton.size());
    ASSERT_GE(s.connection_points.size(), 2u);
    EXPECT_EQ(s.connection_points.front(), 0);
    EXPECT_EQ(s.connection_points.back(), static_cast<int>(s.skeleton.size()) - 1);
    EXPECT_EQ(s.skeleton_path.degree, 3);
    if (s.length < eo.fit.t_stroke) {
      EXPECT_EQ(s.flow_path.degree, 1);
    } else {
      EXPECT_EQ(s.flow_path.degree, 3);
      EXPECT_EQ(s.flow_path.control_points.size(), 5u);
    }
    EXPECT_EQ(s.flesh.vertices.size(), 2 * s.skeleton.size());
    EXPECT_EQ(s.flesh.triangles.size(), 2 * (s.skeleton.size() - 1));
    EXPECT_GT(s.ink_density, 0.2);
    EXPECT_LE(s.ink_density, 1.0);
  }
  EXPECT_TRUE(set.params.contains("fit"));
}

}  // namespace
}  // namespace inkflow
