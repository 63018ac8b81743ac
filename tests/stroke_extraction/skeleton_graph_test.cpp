// Junction handling on drawn masks: crossings continue straight, gaps are bridged.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "stroke_extraction/skeleton_graph.h"
#include "stroke_extraction/stroke_tracing.h"

namespace inkflow {
namespace {

std::vector<Polyline> trace(const cv::Mat& mask) {
  cv::Mat dist, density;
  cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
  mask.convertTo(density, CV_32F, 0.6 / 255.0);
  return trace_strokes(build_skeleton_graph(mask, dist), density, dist);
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
