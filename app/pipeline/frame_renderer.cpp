#include "app/pipeline/frame_renderer.h"

#include <opencv2/imgproc.hpp>

namespace inkflow::pipeline {

FrameRenderer::FrameRenderer(const AnimationScene& scene, int width, int height)
    : scene_(scene), gl_(width, height) {
  gl_.bind();
  renderer_ = std::make_unique<StrokeRenderer>(scene.painting, scene.background, scene.keep_out,
                                               scene.ink_share);
  cv::resize(scene.painting, outside_, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::resize(scene.region, inside_, cv::Size(width, height), 0, 0, cv::INTER_NEAREST);
  const cv::Rect frame(0, 0, width, height);
  const cv::Rect r = cv::boundingRect(inside_);
  box_ = r.empty() ? frame : (cv::Rect(r.x - 2, r.y - 2, r.width + 4, r.height + 4) & frame);
}

cv::Mat FrameRenderer::render(double frame) {
  gl_.bind();
  if (scene_.texture) {
    // (Written into the renderer's own copy of the background: the texture
    // writes its water's pixels only, the rest stays the background.)
    scene_.texture->apply(frame, renderer_->edit_background(scene_.texture->box()));
  }
  // Only the regions' box is drawn and read: outside the regions the frame
  // is the painting, so the pixels there need no GL (on Lan Ying's sample a
  // tenth of the frame is drawn).
  renderer_->draw(scene_.meshes(frame), {0, 0, scene_.painting.cols, scene_.painting.rows}, box_);
  cv::Mat img = outside_.clone();
  gl_.read_pixels(box_).copyTo(img(box_), inside_(box_));
  composite_boats(scene_, frame, img);
  return img;
}

}  // namespace inkflow::pipeline
