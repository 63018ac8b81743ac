// The job of `inkflow paint VIDEO|IMAGE -o out.mp4` (issue 16): a video, or
// a still held for N frames, painted frame after frame. The first frame is
// painted as `inkflow paint` paints a still (same regions, fields and
// strokes; a still's unmoving regions are drawn last and show only their own
// strokes: animation.still_on_top, still_clip); then each frame the fluid
// regions step their solver once, a video's other regions move by
// Horn–Schunck optical flow between consecutive frames, stilled where the
// frames hardly differ (a still's stay still), seeded regions are re-grown and
// mask regions read for the frame, and the strokes are advected, density
// controlled, faded and recoloured (core/painterly/stroke_animation.h). In
// warp mode (Olsen & Maxwell 3.7.1) the first frame and its edge values are
// warped along the fluids instead. The state after any frame is a
// checkpoint a later job resumes from, painting the same frames.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/painterly/paint_config.h"
#include "core/painterly/stroke_animation.h"

namespace inkflow {
class VideoReader;
}

namespace inkflow::pipeline {

/// Whether path names a video by its extension (.mp4 .m4v .mov .avi .mkv .webm).
bool is_video_path(const std::string& path);

/// The frames of a paint animation's input, scaled to the output size.
class PaintFrames {
 public:
  /// path: a video (is_video_path) or an image held still. size: the output
  /// size (default the input's). frames: how many to paint (default: a
  /// video's every frame; required for a still). Throws InputError naming
  /// path (unreadable, no frames) or --frames.
  PaintFrames(const std::string& path, std::optional<cv::Size> size, std::optional<int> frames);
  ~PaintFrames();
  bool still() const { return still_; }
  /// Frames to paint.
  int count() const { return count_; }
  /// Frames the input holds (a still: count()): what mask sequences must match.
  int source_count() const { return source_count_; }
  double fps() const { return fps_; }
  cv::Size size() const { return size_; }
  /// The input's own size (before --size).
  cv::Size native_size() const { return native_; }
  /// Frame index (CV_8UC3 of size()); indices must not go backwards.
  /// Throws InputError naming the video when it ends early or is corrupt.
  cv::Mat frame(int index);
  /// What identifies the input in a checkpoint: its file name and size in bytes.
  std::string identity() const { return identity_; }

 private:
  std::string path_, identity_;
  bool still_ = true;
  int count_ = 0, source_count_ = 0, next_ = 0;
  double fps_ = 24;
  cv::Size size_, native_;
  cv::Mat still_image_, last_;
  std::unique_ptr<VideoReader> video_;
};

/// One mask region's frames: a PNG (the same every frame), a printf pattern
/// of PNGs ("sky_%04d.png", numbered from 0), or a video (non-zero after
/// rounding to 8 bits, i.e. above 127, is in).
class MaskFrames {
 public:
  /// Checks the source holds exactly frames frames (a sequence or a video;
  /// a single PNG holds any number) of size. Throws InputError naming the
  /// mask otherwise.
  MaskFrames(const std::string& path, cv::Size size, int frames);
  ~MaskFrames();
  /// Whether it changes from frame to frame.
  bool sequence() const { return kind_ != 0; }
  /// Frame index as CV_8UC1 (255 in); indices must not go backwards.
  cv::Mat frame(int index);

 private:
  std::string path_;
  int kind_ = 0;  // 0 png, 1 pattern, 2 video
  int next_ = 0;
  cv::Size size_;
  cv::Mat still_, last_;
  std::unique_ptr<VideoReader> video_;
};

/// The path of frame index of a printf pattern ("a_%04d.png").
std::string pattern_path(const std::string& pattern, int index);

/// Paints frames one after another and checkpoints them. Needs headless GL
/// (as `inkflow paint`). Not copyable.
class PaintAnimator {
 public:
  /// config: the paint config; seed: the run's; still: the input is a
  /// still image; size: the frames' size; input: the input's identity
  /// (PaintFrames::identity), part of the checkpoints' fingerprint. Throws
  /// InputError naming the config when warp mode meets a region that is not
  /// a fluid.
  PaintAnimator(const PaintConfig& config, std::uint64_t seed, bool still, cv::Size size,
                const std::string& input);
  ~PaintAnimator();
  PaintAnimator(const PaintAnimator&) = delete;
  PaintAnimator& operator=(const PaintAnimator&) = delete;

  /// Paints frame next_frame(). image: the input's frame (CV_8UC3 of
  /// size); masks: one per config selector (empty for those not a mask
  /// region), that frame's mask (CV_8UC1). Returns the painting (CV_8UC3).
  cv::Mat paint(const cv::Mat& image, const std::vector<cv::Mat>& masks);
  /// The index of the frame paint() paints next (0 at the start).
  int next_frame() const { return next_frame_; }
  /// What the last frame changed, and how many strokes it drew.
  const StrokeFrameReport& last_report() const { return report_; }
  std::size_t stroke_count() const;
  /// The strokes and their animation (tests).
  const StrokeAnimation& animation() const;
  /// The region labels of the last frame (CV_32S) and whether each region
  /// is a fluid (tests).
  const cv::Mat& labels() const { return labels_; }
  std::vector<bool> fluid_regions() const;

  /// The state after the last painted frame, as bytes (CBOR): the run's
  /// fingerprint, the first frame and its masks, every stroke, every
  /// fluid's velocity, pressure and vortex particles, the previous frame
  /// and, in warp mode, the warped image and edge values.
  std::vector<std::uint8_t> checkpoint() const;
  /// Restores a checkpoint() (read from where) into a new animator, which
  /// then paints from its next frame on exactly as the run that wrote it.
  /// Throws InputError naming where when it is not a checkpoint, or was
  /// written by a run with another config, seed, size or input (naming
  /// what differs).
  void resume(const std::vector<std::uint8_t>& bytes, const std::string& where);
  /// What a checkpoint must match: the config in force, seed, size, input.
  const nlohmann::json& run_identity() const { return identity_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int next_frame_ = 0;
  StrokeFrameReport report_;
  cv::Mat labels_;
  nlohmann::json identity_;
};

}  // namespace inkflow::pipeline
