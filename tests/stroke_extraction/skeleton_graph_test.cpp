// Junction handling on drawn masks: crossings continue straight, gaps are bridged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "stroke_extraction/skeleton_graph.h"
#include "stroke_extraction/stroke_tracing.h"

namespace inkflow {
namespace {

std::vector<TracedStroke> trace_all(const cv::Mat& mask) {
  cv::Mat dist, density;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
  mask.convertTo(density, CV_32F, 0.6 / 255.0);
  return trace_strokes(build_skeleton_graph(mask, dist), density, dist);
}

/// Staggered rows of arcs (fish-scale waves) that touch their neighbours:
/// rows 7 px apart, arcs 18 px wide, 2 px antialiased lines.
cv::Mat fish_scale_net(int* arcs) {
  cv::Mat m = cv::Mat::zeros(200, 300, CV_8U);
  *arcs = 0;
  for (int row = 0, y = 30; y < 170; ++row, y += 7)
    for (int x = 30 - (row % 2 ? 9 : 0); x < 270; x += 18, ++*arcs)
      cv::ellipse(m, {x, y}, {9, 6}, 0, 200, 340, cv::Scalar(255), 2, cv::LINE_AA);
  return m > 60;  // as segmentation finds a painted net: its rows touch
}

std::vector<Polyline> trace(const cv::Mat& mask) {
  cv::Mat dist, density;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
  mask.convertTo(density, CV_32F, 0.6 / 255.0);
  std::vector<Polyline> out;
  for (TracedStroke& t : trace_strokes(build_skeleton_graph(mask, dist), density, dist))
    out.push_back(std::move(t.line));
  return out;
}

double straightness(const Polyline& l) {
  return distance(l.front(), l.back()) / std::max(1e-9, polyline_length(l));
}

TEST(StrokeTracing, CrossingStrokesContinueStraight) {
  cv::Mat m = cv::Mat::zeros(200, 200, CV_8U);
  cv::line(m, {20, 100}, {180, 100}, 255, 5);
  cv::line(m, {40, 30}, {160, 170}, 255, 5);
  const auto strokes = trace(m);
  ASSERT_EQ(strokes.size(), 2u);
  for (const auto& s : strokes) {
    EXPECT_GT(polyline_length(s), 140.0);
    EXPECT_GT(straightness(s), 0.97);
  }
}

TEST(StrokeTracing, TouchingStrokeEndsAtTheOther) {
  cv::Mat m = cv::Mat::zeros(200, 200, CV_8U);
  cv::line(m, {20, 100}, {180, 100}, 255, 5);
  cv::line(m, {100, 20}, {100, 98}, 255, 5);
  const auto strokes = trace(m);
  ASSERT_EQ(strokes.size(), 2u);
  int long_ones = 0;
  for (const auto& s : strokes) {
    EXPECT_GT(straightness(s), 0.97);
    long_ones += polyline_length(s) > 140.0;
  }
  EXPECT_EQ(long_ones, 1);
}

TEST(StrokeTracing, DryBrushGapIsBridged) {
  cv::Mat m = cv::Mat::zeros(100, 200, CV_8U);
  cv::line(m, {20, 50}, {95, 50}, 255, 5);
  cv::line(m, {100, 50}, {180, 50}, 255, 5);
  const auto strokes = trace(m);
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_GT(polyline_length(strokes[0]), 150.0);
}

TEST(StrokeTracing, ParallelNeighboursAreNotJoined) {
  cv::Mat m = cv::Mat::zeros(100, 200, CV_8U);
  cv::line(m, {20, 40}, {180, 40}, 255, 4);
  cv::line(m, {20, 60}, {180, 60}, 255, 4);
  EXPECT_EQ(trace(m).size(), 2u);
}

// A fish-scale net: every contact between arcs is a fork a few pixels from
// the next, so the junctions must not chain into one (merge_span_factor), and
// no stroke may run on through the net's contacts (extraction.graph.
// mesh_min_cycles): until both, the net traced as a few long zigzags across it.
TEST(StrokeTracing, ANetOfTouchingArcsIsTracedArcByArc) {
  int arcs = 0;
  const cv::Mat m = fish_scale_net(&arcs);
  cv::Mat dist;
  cv::distanceTransform(m, dist, cv::DIST_L2, 5);
  const SkeletonGraph g = build_skeleton_graph(m, dist);
  // Unbounded merging chains the whole net into a junction or two.
  SkeletonGraphOptions chained;
  chained.merge_span_factor = 1e6;
  const std::size_t chained_junctions = build_skeleton_graph(m, dist, chained).junctions.size();
  EXPECT_LE(chained_junctions, 5u);
  EXPECT_GE(3 * static_cast<int>(g.junctions.size()), arcs);  // a contact between two rows
  EXPECT_TRUE(std::all_of(g.junctions.begin(), g.junctions.end(),
                          [](const SkeletonJunction& j) { return j.in_mesh; }));
  const std::vector<TracedStroke> strokes = trace_all(m);
  double longest = 0;
  int flagged = 0;
  for (const TracedStroke& t : strokes) {
    longest = std::max(longest, polyline_length(t.line));
    flagged += t.net_arc;
  }
  std::printf(
      "net of %d arcs: %zu junctions (%zu merged without a bound), %zu strokes, the longest "
      "%.1f px\n",
      arcs, g.junctions.size(), chained_junctions, strokes.size(), longest);
  EXPECT_LE(longest, 40.0);  // an arc is 19 px from tip to tip
  EXPECT_GE(flagged, static_cast<int>(0.95 * strokes.size()));
  // Tracing through the junctions (no mesh test) runs long zigzags across it.
  SkeletonGraphOptions no_mesh;
  no_mesh.mesh_min_cycles = 1 << 30;
  cv::Mat density;
  m.convertTo(density, CV_32F, 0.6 / 255.0);
  double longest_through = 0;
  for (const TracedStroke& t : trace_strokes(build_skeleton_graph(m, dist, no_mesh), density, dist))
    longest_through = std::max(longest_through, polyline_length(t.line));
  EXPECT_GT(longest_through, 60.0);
}

// A lattice of long strokes crossing (a rock's cross-hatching, strokes laid
// over strokes) has as many cycles as a net but long sides: it is no mesh,
// and each stroke runs straight through its crossings.
TEST(StrokeTracing, ALatticeOfLongCrossingStrokesIsNoMesh) {
  cv::Mat m = cv::Mat::zeros(300, 300, CV_8U);
  for (int k = 0; k < 5; ++k) {
    cv::line(m, {20, 40 + 50 * k}, {280, 40 + 50 * k}, 255, 4);
    cv::line(m, {40 + 50 * k, 20}, {60 + 50 * k, 280}, 255, 4);
  }
  cv::Mat dist;
  cv::distanceTransform(m, dist, cv::DIST_L2, 5);
  const SkeletonGraph g = build_skeleton_graph(m, dist);
  EXPECT_GE(g.junctions.size(), 25u);
  EXPECT_TRUE(std::none_of(g.junctions.begin(), g.junctions.end(),
                           [](const SkeletonJunction& j) { return j.in_mesh; }));
  const auto strokes = trace(m);
  ASSERT_EQ(strokes.size(), 10u);
  for (const auto& s : strokes) {
    EXPECT_GT(polyline_length(s), 240.0);
    EXPECT_GT(straightness(s), 0.97);
  }
}

TEST(SkeletonGraph, SpursOfABlobAreStrippedAndJunctionsFound) {
  cv::Mat m = cv::Mat::zeros(200, 200, CV_8U);
  cv::line(m, {20, 100}, {180, 100}, 255, 5);
  cv::line(m, {40, 30}, {160, 170}, 255, 5);
  cv::Mat dist;
  cv::distanceTransform(m, dist, cv::DIST_L2, 5);
  const SkeletonGraph g = build_skeleton_graph(m, dist);
  ASSERT_EQ(g.junctions.size(), 1u);
  EXPECT_NEAR(g.junctions[0].centre.y, 100.0, 3.0);
  EXPECT_EQ(g.branches.size(), 4u);
}

}  // namespace
}  // namespace inkflow
