// The moving painting as a viewer sees it (issue 4, "Measured"): frames from
// the whole pipeline on a synthetic painting — extraction, field, groups,
// timeline, inpainted background, the shared GL stroke renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/animation/background.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/field/build_field.h"
#include "core/synth/synthetic_painting.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

namespace inkflow {
namespace {

struct Movie {
  SynthPainting p;
  StrokeSet set;
  FieldResult field;
  std::vector<cv::Mat> frames;
};

Movie make_movie(std::uint64_t seed, int n_frames) {
  Movie m;
  SynthOptions o;
  o.seed = seed;
  o.strokes = 60;
  m.p = generate_synthetic_painting(o);
  m.set = extract_strokes(m.p.image, {}, {});
  FieldOptions fo;
  fo.direction = m.p.truth.flow.direction;
  NullProgress np;
  m.field =
      build_field(m.set, m.p.truth.flow_region, obstacle_mask_from_strokes(m.set), {}, fo, np);
  const PatternGroups groups = group_strokes(m.set.strokes, m.field.field, m.field.regions);
  std::vector<unsigned char> blocked = m.field.solid;
  const auto circ = circulating_mask(m.field.field, m.field.regions);
  for (std::size_t c = 0; c < blocked.size(); ++c) blocked[c] = blocked[c] || circ[c];
  const StrokeTimeline tl(m.set.strokes, groups, m.field.field, blocked);
  std::vector<SkeletalStroke> moving;
  for (std::size_t k = 0; k < m.set.strokes.size(); ++k)
    if (groups.group_of[k] >= 0) moving.push_back(m.set.strokes[k]);
  const cv::Mat background = inpaint_strokes(m.p.image, moving);
  HeadlessGlContext gl(m.p.image.cols, m.p.image.rows);
  gl.bind();
  const StrokeRenderer r(m.p.image, background);
  for (int f = 0; f < n_frames; ++f) {
    std::vector<StrokeMesh> meshes;
    for (std::size_t k = 0; k < m.set.strokes.size(); ++k)
      if (groups.group_of[k] < 0) meshes.push_back(painted_mesh(m.set.strokes[k]));
    for (const auto& in : tl.at(f)) meshes.push_back(instance_mesh(m.set.strokes[in.stroke], in));
    r.draw(meshes, {0, 0, m.p.image.cols, m.p.image.rows});
    m.frames.push_back(gl.read_pixels());
  }
  return m;
}

TEST(Animate, FrameZeroIsThePaintingAndInkMovesWithTheField) {
  const Movie m = make_movie(41, 80);
  cv::Mat g0, gp, d;
  cv::cvtColor(m.frames[0], g0, cv::COLOR_BGR2GRAY);
  cv::cvtColor(m.p.image, gp, cv::COLOR_BGR2GRAY);
  cv::absdiff(g0, gp, d);
  const double mad0 = cv::mean(d)[0];
  // Dense optical flow between consecutive frames where ink moves.
  double angle = 0;
  int n = 0;
  for (int t = 30; t < 78; t += 4) {
    cv::Mat a, b, flow;
    cv::cvtColor(m.frames[t], a, cv::COLOR_BGR2GRAY);
    cv::cvtColor(m.frames[t + 1], b, cv::COLOR_BGR2GRAY);
    cv::calcOpticalFlowFarneback(a, b, flow, 0.5, 3, 15, 3, 5, 1.2, 0);
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    for (int y = 0; y < a.rows; y += 2)
      for (int x = 0; x < a.cols; x += 2) {
        if (diff.at<uchar>(y, x) < 3) continue;
        const cv::Point2f f = flow.at<cv::Point2f>(y, x);
        if (std::hypot(f.x, f.y) < 0.2) continue;
        const Vec2 u = m.field.field.sample({x + 0.5, y + 0.5});
        if (norm(u) < 1e-3) continue;
        angle += angle_between_deg({f.x, f.y}, u);
        ++n;
      }
  }
  std::printf("frame 0 MAD %.2f grey levels; optical flow vs field %.1f deg over %d samples\n",
              mad0, angle / std::max(1, n), n);
  EXPECT_LE(mad0, 4.0);
  ASSERT_GT(n, 500);
  EXPECT_LE(angle / n, 25.0);
}

}  // namespace
}  // namespace inkflow
