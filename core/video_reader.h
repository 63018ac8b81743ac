// Decoding a video file to frames through FFmpeg's libraries (libavformat,
// libavcodec, libswscale): what the tests use to check the encoded outputs,
// and the input of painterly animation.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace inkflow {

/// Reads the first video stream of a file, frame by frame. Not copyable.
class VideoReader {
 public:
  /// Opens path. Throws InputError naming path when it is missing, not a
  /// video, or its codec cannot be decoded.
  explicit VideoReader(const std::string& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  /// The next frame, CV_8UC3 BGR (sRGB, converted with the stream's colour
  /// matrix and range), width() x height(); std::nullopt at the end. Throws
  /// InputError naming the file when the stream is corrupt.
  std::optional<cv::Mat> next();

  int width() const;
  int height() const;
  /// Frames per second (the stream's average rate; 0 when unknown).
  double fps() const;
  /// Frames the container says the stream holds (its frame count, else its
  /// duration times fps, rounded); 0 when it says neither.
  int frame_count() const;
  /// The codec's name ("h264", "vp9", ...).
  std::string codec() const;
  /// The stream's colour tags as "primaries/transfer/matrix/range" in
  /// FFmpeg's names ("bt709/bt709/bt709/tv"; "unknown" where untagged).
  std::string colour_tags() const;
  /// Whether the frame last returned by next() was a keyframe.
  bool last_was_keyframe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkflow
