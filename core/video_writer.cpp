#include "core/video_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/av_error.h"
#include "core/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace inkflow {

namespace {

struct FormatInfo {
  const char* muxer;
  const char* encoder;
  AVPixelFormat pixels;
  const char* name;
};

FormatInfo format_info(VideoFormat f) {
  switch (f) {
    case VideoFormat::kH264:
      return {"mp4", "libx264", AV_PIX_FMT_YUV420P, "H.264 MP4"};
    case VideoFormat::kVp9:
      return {"webm", "libvpx-vp9", AV_PIX_FMT_YUV420P, "VP9 WebM"};
    case VideoFormat::kProRes:
      return {"mov", "prores_ks", AV_PIX_FMT_YUV422P10LE, "ProRes 422 HQ MOV"};
    case VideoFormat::kFfv1:
      return {"matroska", "ffv1", AV_PIX_FMT_BGR0, "FFV1 lossless MKV"};
    case VideoFormat::kWebp:
      return {"webp", "libwebp_anim", AV_PIX_FMT_YUV420P, "animated WebP"};
  }
  INKFLOW_CHECK(false);
  return {};
}

struct Dict {
  AVDictionary* d = nullptr;
  ~Dict() { av_dict_free(&d); }
  void set(const char* k, const std::string& v) { av_dict_set(&d, k, v.c_str(), 0); }
};

}  // namespace

VideoFormat video_format_for_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4" || ext == ".m4v") return VideoFormat::kH264;
  if (ext == ".webm") return VideoFormat::kVp9;
  if (ext == ".mov") return VideoFormat::kProRes;
  if (ext == ".mkv") return VideoFormat::kFfv1;
  if (ext == ".webp") return VideoFormat::kWebp;
  throw InputError(path,
                   "unknown video extension '" + ext +
                       "' (use .mp4 H.264, .webm VP9, .mov ProRes, .mkv FFV1 or .webp preview)");
}

const char* video_format_name(VideoFormat format) {
  return format_info(format).name;
}

int VideoOptions::crf_for(VideoFormat format) const {
  if (crf >= 0) return format == VideoFormat::kH264 ? std::min(crf, 51) : crf;
  return format == VideoFormat::kVp9 ? 20 : 10;
}

struct VideoWriter::Impl {
  std::string path;
  VideoFormat format;
  VideoClip clip;
  VideoOptions options;
  int keyint = 1;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t next_pts = 0;
  bool finished = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&ctx);
    if (fmt) {
      if (fmt->pb && !(fmt->oformat->flags & AVFMT_NOFILE)) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }

  /// A failure once the file is open (disk full, I/O): exit 1, old file kept.
  [[noreturn]] void write_failed(const std::string& what, int err) const {
    throw WriteError(path, what + ": " + av_error_text(err) + " (the old file, if any, is kept)");
  }

  /// Sends frame (nullptr = flush) and writes every packet the encoder gives.
  void encode(AVFrame* f) {
    int err = avcodec_send_frame(ctx, f);
    if (err < 0) write_failed("could not encode a frame", err);
    for (;;) {
      err = avcodec_receive_packet(ctx, packet);
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) break;
      if (err < 0) write_failed("could not encode a frame", err);
      av_packet_rescale_ts(packet, ctx->time_base, stream->time_base);
      packet->stream_index = stream->index;
      err = av_interleaved_write_frame(fmt, packet);
      if (err < 0) write_failed("could not write", err);
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, VideoFormat format, const VideoClip& clip,
                         const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  // The encoders' statistics are not for the user; errors still show.
  av_log_set_level(AV_LOG_ERROR);
  Impl& m = *impl_;
  m.path = path;
  m.format = format;
  m.clip = clip;
  m.options = options;
  INKFLOW_CHECK(clip.width > 0 && clip.height > 0 && clip.fps > 0);
  const FormatInfo info = format_info(format);
  if (format != VideoFormat::kFfv1 && format != VideoFormat::kWebp &&
      (clip.width % 2 || clip.height % 2))
    throw InputError(path, std::string(info.name) + " needs an even width and height, not " +
                               std::to_string(clip.width) + "x" + std::to_string(clip.height));
  const AVCodec* codec = avcodec_find_encoder_by_name(info.encoder);
  if (!codec)
    throw ProcessingError(path + ": this FFmpeg has no " + info.encoder + " encoder for " +
                          info.name);
  int err = avformat_alloc_output_context2(&m.fmt, nullptr, info.muxer, path.c_str());
  if (err < 0 || !m.fmt) throw ProcessingError(path + ": no " + info.muxer + " muxer");
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.ctx = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.stream || !m.ctx || !m.frame || !m.packet) throw ProcessingError(path + ": out of memory");

  const AVRational rate = av_d2q(clip.fps, 100000);
  m.ctx->width = clip.width;
  m.ctx->height = clip.height;
  m.ctx->time_base = av_inv_q(rate);
  m.ctx->framerate = rate;
  m.ctx->pix_fmt = info.pixels;
  m.ctx->thread_count = 0;  // as many as the machine has
  // Keyframes: one for loops and short clips (still paper never pulses, the
  // loop restarts on a keyframe), else every keyframe_seconds or 10 s.
  const int frames = std::max(1, clip.frames);
  if (options.keyframe_seconds > 0)
    m.keyint = std::max(1, static_cast<int>(std::lround(options.keyframe_seconds * clip.fps)));
  else if (clip.loop || frames <= static_cast<int>(std::lround(20 * clip.fps)))
    m.keyint = frames;
  else
    m.keyint = static_cast<int>(std::lround(10 * clip.fps));
  m.ctx->gop_size = m.keyint;
  m.ctx->keyint_min = m.keyint;
  if (format != VideoFormat::kFfv1) {
    m.ctx->color_primaries = AVCOL_PRI_BT709;
    m.ctx->color_trc = AVCOL_TRC_BT709;
    m.ctx->colorspace = AVCOL_SPC_BT709;
    m.ctx->color_range = AVCOL_RANGE_MPEG;
  }
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

  Dict copts, mopts;
  const int crf = options.crf_for(format);
  switch (format) {
    case VideoFormat::kH264:
      copts.set("preset", options.preset);
      copts.set("profile", "high");
      if (clip.loop) {
        // A loop restarts on its keyframe: rate control that spends more on
        // the keyframe than on the frames before the wrap (CRF's macroblock
        // tree) makes the decoded last frame visibly softer than the first.
        // A constant quantiser, without the tree, codes them alike.
        copts.set("qp", std::to_string(crf));
        copts.set("x264-params", "scenecut=0:open-gop=0:mbtree=0");
      } else {
        copts.set("crf", std::to_string(crf));
        // No scene-cut keyframes: the interval above is the only one.
        copts.set("x264-params", "scenecut=0:open-gop=0");
      }
      mopts.set("movflags", "+faststart");
      break;
    case VideoFormat::kVp9:
      m.ctx->bit_rate = 0;
      copts.set("crf", std::to_string(crf));
      copts.set("deadline", "good");
      copts.set("cpu-used", "2");
      copts.set("row-mt", "1");
      break;
    case VideoFormat::kProRes:
      copts.set("profile", "3");  // HQ
      copts.set("vendor", "apl0");
      m.ctx->gop_size = 1;
      break;
    case VideoFormat::kFfv1:
      copts.set("level", "3");
      copts.set("slicecrc", "1");
      m.ctx->gop_size = 1;
      break;
    case VideoFormat::kWebp:
      copts.set("quality", std::to_string(options.webp_quality));
      copts.set("lossless", "0");
      mopts.set("loop", "0");  // forever
      break;
  }
  if (format == VideoFormat::kProRes || format == VideoFormat::kFfv1) m.keyint = 1;
  err = avcodec_open2(m.ctx, codec, &copts.d);
  if (err < 0)
    throw ProcessingError(path + ": the " + info.encoder +
                          " encoder refused the settings: " + av_error_text(err));
  err = avcodec_parameters_from_context(m.stream->codecpar, m.ctx);
  if (err < 0) throw ProcessingError(path + ": " + av_error_text(err));
  m.stream->time_base = m.ctx->time_base;
  m.stream->avg_frame_rate = rate;
  if (!(m.fmt->oformat->flags & AVFMT_NOFILE)) {
    err = avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (err < 0) throw InputError(path, "could not be opened for writing: " + av_error_text(err));
  }
  err = avformat_write_header(m.fmt, &mopts.d);
  if (err < 0) m.write_failed("could not write the header", err);

  m.frame->format = m.ctx->pix_fmt;
  m.frame->width = clip.width;
  m.frame->height = clip.height;
  m.frame->color_primaries = m.ctx->color_primaries;
  m.frame->color_trc = m.ctx->color_trc;
  m.frame->colorspace = m.ctx->colorspace;
  m.frame->color_range = m.ctx->color_range;
  err = av_frame_get_buffer(m.frame, 0);
  if (err < 0) throw ProcessingError(path + ": out of memory for a frame");
  m.sws = sws_getContext(clip.width, clip.height, AV_PIX_FMT_BGR24, clip.width, clip.height,
                         m.ctx->pix_fmt, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT,
                         nullptr, nullptr, nullptr);
  if (!m.sws) throw ProcessingError(path + ": no colour conversion to the encoder's pixels");
  if (format != VideoFormat::kFfv1) {
    // sRGB pixels to BT.709 limited-range YCbCr, matching the stream's tags.
    const int* coeffs = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(m.sws, coeffs, 1, coeffs, 0, 0, 1 << 16, 1 << 16);
  }
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const cv::Mat& bgr) {
  Impl& m = *impl_;
  INKFLOW_CHECK(!m.finished);
  INKFLOW_CHECK(bgr.type() == CV_8UC3 && bgr.cols == m.clip.width && bgr.rows == m.clip.height);
  int err = av_frame_make_writable(m.frame);
  if (err < 0) throw ProcessingError(m.path + ": out of memory for a frame");
  const cv::Mat src = bgr.isContinuous() ? bgr : bgr.clone();
  const std::uint8_t* planes[1] = {src.data};
  const int strides[1] = {static_cast<int>(src.step[0])};
  sws_scale(m.sws, planes, strides, 0, m.clip.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  m.frame->pict_type = AV_PICTURE_TYPE_NONE;
  m.encode(m.frame);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  m.encode(nullptr);
  int err = av_write_trailer(m.fmt);
  if (err < 0) m.write_failed("could not finish the file", err);
  if (m.fmt->pb && !(m.fmt->oformat->flags & AVFMT_NOFILE)) {
    avio_flush(m.fmt->pb);
    if (m.fmt->pb->error < 0) m.write_failed("could not write", m.fmt->pb->error);
    err = avio_closep(&m.fmt->pb);
    if (err < 0) m.write_failed("could not be closed", err);
  }
}

int VideoWriter::keyframe_interval() const {
  return impl_->keyint;
}

nlohmann::json VideoWriter::record() const {
  const Impl& m = *impl_;
  const FormatInfo info = format_info(m.format);
  nlohmann::json j = {{"format", info.name},
                      {"encoder", info.encoder},
                      {"pixels", av_get_pix_fmt_name(info.pixels)},
                      {"keyframe_interval", m.keyint},
                      {"options", options_to_json(m.options)}};
  if (m.format == VideoFormat::kH264 && m.clip.loop)
    j["qp"] = m.options.crf_for(m.format);  // constant quantiser for loops
  else if (m.format == VideoFormat::kH264 || m.format == VideoFormat::kVp9)
    j["crf"] = m.options.crf_for(m.format);
  if (m.format != VideoFormat::kFfv1) j["colour"] = "BT.709, limited range";
  return j;
}

}  // namespace inkflow
