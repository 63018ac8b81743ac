// The headless OpenGL context renders and reads back (Mesa EGL, surfaceless).
#include "walkthrough/headless_gl.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

namespace inkflow {
namespace {

/// Clears the bound framebuffer to background, then the GL rectangle (x, y,
/// w, h; GL's y is up) to box (RGB in [0, 1]) with a scissored clear.
void clear_with_box(cv::Vec3f background, cv::Rect gl_box, cv::Vec3f box) {
  glClearColor(background[0], background[1], background[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(gl_box.x, gl_box.y, gl_box.width, gl_box.height);
  glClearColor(box[0], box[1], box[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

TEST(HeadlessGl, ClearsAndReadsBackTopRowFirst) {
  HeadlessGlContext ctx(64, 48);
  std::printf("renderer: %s\n", ctx.renderer().c_str());
  ctx.bind();
  // The top quarter red: GL's y is up.
  clear_with_box({0.2f, 0.4f, 0.8f}, {0, 36, 64, 12}, {1, 0, 0});
  const cv::Mat img = ctx.read_pixels();
  ASSERT_EQ(img.cols, 64);
  ASSERT_EQ(img.rows, 48);
  const cv::Vec3b top = img.at<cv::Vec3b>(2, 10), bottom = img.at<cv::Vec3b>(40, 10);
  EXPECT_EQ(top, cv::Vec3b(0, 0, 255));
  EXPECT_NEAR(bottom[0], 204, 1);
  EXPECT_NEAR(bottom[1], 102, 1);
  EXPECT_NEAR(bottom[2], 51, 1);
}

// read_pixels(box) takes its box top-left, y down, as the rest of inkflow
// does: a box near the top-left corner is read from there.
TEST(HeadlessGl, ReadsABoxBackTopRowFirst) {
  HeadlessGlContext ctx(64, 48);
  ctx.bind();
  // Green at rows 3..12, columns 5..24 (GL's y is up: rows 35..44 from the bottom).
  clear_with_box({0, 0, 0}, {5, 35, 20, 10}, {0, 1, 0});
  const cv::Mat img = ctx.read_pixels();
  const cv::Rect part(2, 1, 30, 20);  // off the centre, so a flipped read differs
  const cv::Mat read = ctx.read_pixels(part);
  ASSERT_EQ(read.size(), part.size());
  EXPECT_EQ(cv::norm(read, img(part), cv::NORM_INF), 0);
  EXPECT_EQ(read.at<cv::Vec3b>(2, 3), cv::Vec3b(0, 255, 0));  // frame (3, 5)
  EXPECT_EQ(read.at<cv::Vec3b>(12, 3), cv::Vec3b(0, 0, 0));   // frame (13, 5)
  EXPECT_EQ(read.at<cv::Vec3b>(2, 23), cv::Vec3b(0, 0, 0));   // frame (3, 25)
}

}  // namespace
}  // namespace inkflow
