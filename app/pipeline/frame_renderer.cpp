#include "app/pipeline/frame_renderer.h"

#include <opencv2/imgproc.hpp>

namespace inkflow::pipeline {

FrameRenderer::FrameRenderer(const AnimationScene& scene, int width, int height)
    : scene_(scene), gl_(width, height) {
  gl_.bind();
  renderer_ = std::make_unique<StrokeRenderer>(scene.painting, scene.background, scene.keep_out,
                                               scene.ink_share);
  if (scene.texture) base_ = scene.background.clone();
  cv::resize(scene.painting, outside_, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::resize(scene.region, inside_, cv::Size(width, height), 0, 0, cv::INTER_NEAREST);
}

cv::Mat FrameRenderer::render(double frame) {
  gl_.bind();
  if (scene_.texture) {
    scene_.texture->apply(frame, base_);
    renderer_->update_background(base_, scene_.texture->box());
  }
  renderer_->draw(scene_.meshes(frame), {0, 0, scene_.painting.cols, scene_.painting.rows});
  cv::Mat img = gl_.read_pixels();
  outside_.copyTo(img, inside_ == 0);
  composite_boats(scene_, frame, img);
  return img;
}

}  // namespace inkflow::pipeline
