#include "app/pipeline/video_outputs.h"

#include "app/pipeline/input_checks.h"
#include "core/json_io.h"

namespace inkflow::pipeline {

void VideoOutputs::check(const std::vector<std::string>& paths,
                         const std::vector<std::string>& inputs) {
  for (const auto& p : paths) {
    check_output_path(p);
    check_not_an_input(p, inputs);
    check_not_an_input(p + ".json", inputs);  // the record written beside it
    video_format_for_path(p);
  }
}

VideoOutputs::VideoOutputs(const std::vector<std::string>& paths, const VideoClip& clip,
                           const VideoOptions& options)
    : paths_(paths) {
  for (const auto& p : paths)
    writers_.push_back(
        std::make_unique<VideoWriter>(outputs_.add(p), video_format_for_path(p), clip, options));
}

void VideoOutputs::write(const cv::Mat& frame) {
  for (auto& w : writers_) w->write(frame);
}

void VideoOutputs::finish(const nlohmann::json& record) {
  for (auto& w : writers_) w->finish();
  for (std::size_t k = 0; k < paths_.size(); ++k) {
    nlohmann::json r = record;
    r["video"] = writers_[k]->record();
    write_json_file(outputs_.add(paths_[k] + ".json"), r);
  }
  outputs_.commit();
}

}  // namespace inkflow::pipeline
