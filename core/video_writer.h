// Encoding frames to a video file through FFmpeg's libraries (libavcodec,
// libavformat, libswscale): H.264 MP4 for players, VP9 WebM for the web,
// ProRes MOV or FFV1 MKV for editors, animated WebP as a preview. The
// container comes from the output's extension.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "core/options_schema.h"

namespace inkflow {

/// What a video file holds, chosen from its extension.
enum class VideoFormat {
  kH264,    ///< .mp4 / .m4v: H.264 High, yuv420p, BT.709 tags, faststart
  kVp9,     ///< .webm: VP9, yuv420p, constant quality
  kProRes,  ///< .mov: ProRes 422 HQ, yuv422p10le (for editors)
  kFfv1,    ///< .mkv: FFV1 lossless RGB (for editors and archives)
  kWebp,    ///< .webp: animated WebP that loops forever (a preview)
};

/// The format path's extension asks for (case-insensitive). Throws
/// InputError naming path for any other extension, listing the known ones.
VideoFormat video_format_for_path(const std::string& path);

/// A short name ("H.264 MP4", ...), for messages and records.
const char* video_format_name(VideoFormat format);

/// Encoder settings. Written into the animation record beside the video.
struct VideoOptions {
  /// Constant rate factor of H.264 (0..51) and VP9 (0..63): lower is better
  /// and larger. -1 = the format's default, visually lossless for paintings:
  /// 10 for H.264 (>= 45 dB PSNR against the rendered frames), 20 for VP9.
  /// An H.264 loop is coded with this as a constant quantiser instead, so
  /// the frame before the wrap is as sharp as the keyframe after it.
  int crf = -1;
  /// x264 speed preset (ultrafast ... veryslow); slower packs the same
  /// quality into fewer bytes. "fast" (x264's own default is "medium"): on a
  /// 1920 x 1920 clip of Wang Ximeng's lake at CRF 10 it encoded 10 s in 34.8
  /// s against 43.7 s (2 cores), 49.3 dB against 49.6 dB PSNR, 2 % smaller.
  std::string preset = "fast";
  /// Seconds between keyframes. 0 = chosen for the clip: a clip of up to 20 s
  /// (and every loop) has one keyframe, at its first frame, so still paper
  /// never pulses; longer clips get one every 10 s for seeking.
  double keyframe_seconds = 0;
  /// WebP quality (0..100) of the preview.
  int webp_quality = 80;

  /// The CRF actually used for format (crf, or the format's default).
  int crf_for(VideoFormat format) const;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("crf", crf,
      {"", Range::between(-1, 63),
       "constant rate factor (H.264 0..51, VP9 0..63; lower = better; H.264 loops: constant "
       "quantiser); -1 = visually lossless default (10 H.264, 20 VP9)"});
    v.choice("preset", preset,
             {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
              "veryslow"},
             {"", {}, "x264 speed preset"});
    v("keyframe_seconds", keyframe_seconds,
      {"s", Range::at_least(0),
       "seconds between keyframes; 0 = one keyframe for clips up to 20 s and loops, else 10 s"});
    v("webp_quality", webp_quality, {"", Range::between(0, 100), "quality of a WebP preview"});
  }
};

/// The clip a VideoWriter encodes.
struct VideoClip {
  int width = 0;      ///< pixels; H.264/VP9/ProRes need it even
  int height = 0;     ///< pixels
  double fps = 30;    ///< frames per second
  int frames = 0;     ///< frames that will be written (for the keyframe interval)
  bool loop = false;  ///< the clip loops: one keyframe, at frame 0
};

/// Writes frames to a video file. Not copyable.
class VideoWriter {
 public:
  /// Opens path and writes the container's header. format: the encoding
  /// (video_format_for_path of the final name, so path may be a temporary
  /// name). Throws InputError naming path when it cannot be opened, and
  /// ProcessingError when the encoder is missing or refuses the settings.
  VideoWriter(const std::string& path, VideoFormat format, const VideoClip& clip,
              const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame: CV_8UC3 BGR, clip.width x clip.height, sRGB.
  /// Throws InputError naming the file on a write failure (disk full).
  void write(const cv::Mat& bgr);
  /// Flushes the encoder, writes the trailer (and, for MP4, moves the index
  /// to the front) and closes the file. Throws InputError naming the file on
  /// a write failure. Without finish() the file is incomplete.
  void finish();

  /// Frames between keyframes the encoder was given.
  int keyframe_interval() const;
  /// The settings as JSON (format, codec, crf, preset, keyframe interval).
  nlohmann::json record() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkflow
