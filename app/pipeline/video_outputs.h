// The video files of one render (`inkflow animate`, `inkflow tour`): an
// encoder for every -o, each file written beside its path and renamed into
// place, with a record of what made it, only when all are finished.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/video_writer.h"

namespace inkflow::pipeline {

class VideoOutputs {
 public:
  /// Checks every path before the work starts: a writable folder, a known
  /// video extension (video_format_for_path), and neither it nor its record
  /// (PATH.json) one of inputs.
  /// InputError naming the path otherwise.
  static void check(const std::vector<std::string>& paths, const std::vector<std::string>& inputs);

  /// Opens an encoder for every path (none: nothing is written).
  VideoOutputs(const std::vector<std::string>& paths, const VideoClip& clip,
               const VideoOptions& options);
  /// One frame (CV_8UC3 BGR, clip.width x clip.height) to every file.
  void write(const cv::Mat& frame);
  /// Finishes every file, writes PATH.json (record plus "video": the
  /// encoder's settings) beside each and renames them all into place.
  void finish(const nlohmann::json& record);

 private:
  std::vector<std::string> paths_;
  OutputSet outputs_;
  std::vector<std::unique_ptr<VideoWriter>> writers_;
};

}  // namespace inkflow::pipeline
