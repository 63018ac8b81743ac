#include "core/video_reader.h"

#include <cmath>
#include <filesystem>

#include "core/av_error.h"
#include "core/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace inkflow {

struct VideoReader::Impl {
  std::string path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int stream = -1;
  bool draining = false, done = false, keyframe = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&ctx);
    if (fmt) avformat_close_input(&fmt);
  }
};

VideoReader::VideoReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "no such video file");
  int err = avformat_open_input(&m.fmt, path.c_str(), nullptr, nullptr);
  if (err < 0) throw InputError(path, "not a readable video: " + av_error_text(err));
  err = avformat_find_stream_info(m.fmt, nullptr);
  if (err < 0) throw InputError(path, "not a readable video: " + av_error_text(err));
  const AVCodec* codec = nullptr;
  m.stream = av_find_best_stream(m.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (m.stream < 0 || !codec) throw InputError(path, "holds no video stream inkflow can decode");
  m.ctx = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.ctx || !m.frame || !m.packet) throw ProcessingError(path + ": out of memory");
  avcodec_parameters_to_context(m.ctx, m.fmt->streams[m.stream]->codecpar);
  m.ctx->thread_count = 0;
  err = avcodec_open2(m.ctx, codec, nullptr);
  if (err < 0) throw InputError(path, "its video codec cannot be decoded: " + av_error_text(err));
  if (m.ctx->width <= 0 || m.ctx->height <= 0) throw InputError(path, "its video has no size");
}

VideoReader::~VideoReader() = default;

int VideoReader::frame_count() const {
  const AVStream* st = impl_->fmt->streams[impl_->stream];
  if (st->nb_frames > 0) return static_cast<int>(st->nb_frames);
  const double f = fps();
  if (st->duration > 0 && f > 0)
    return static_cast<int>(std::lround(st->duration * av_q2d(st->time_base) * f));
  if (impl_->fmt->duration > 0 && f > 0)
    return static_cast<int>(std::lround(impl_->fmt->duration / double(AV_TIME_BASE) * f));
  return 0;
}

std::optional<cv::Mat> VideoReader::next() {
  Impl& m = *impl_;
  while (!m.done) {
    int err = avcodec_receive_frame(m.ctx, m.frame);
    if (err == 0) {
      m.keyframe = m.frame->key_frame != 0;
      const auto pix = static_cast<AVPixelFormat>(m.frame->format);
      m.sws = sws_getCachedContext(m.sws, m.frame->width, m.frame->height, pix, m.frame->width,
                                   m.frame->height, AV_PIX_FMT_BGR24,
                                   SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
                                   nullptr, nullptr);
      if (!m.sws) throw InputError(m.path, "its pixel format cannot be converted");
      const int space =
          m.frame->colorspace == AVCOL_SPC_BT470BG || m.frame->colorspace == AVCOL_SPC_SMPTE170M
              ? SWS_CS_ITU601
              : SWS_CS_ITU709;
      const int full = m.frame->color_range == AVCOL_RANGE_JPEG ? 1 : 0;
      const int* coeffs = sws_getCoefficients(space);
      sws_setColorspaceDetails(m.sws, coeffs, full, coeffs, 1, 0, 1 << 16, 1 << 16);
      cv::Mat out(m.frame->height, m.frame->width, CV_8UC3);
      std::uint8_t* planes[1] = {out.data};
      const int strides[1] = {static_cast<int>(out.step[0])};
      sws_scale(m.sws, m.frame->data, m.frame->linesize, 0, m.frame->height, planes, strides);
      av_frame_unref(m.frame);
      return out;
    }
    if (err == AVERROR_EOF) {
      m.done = true;
      break;
    }
    if (err != AVERROR(EAGAIN)) throw InputError(m.path, "corrupt video: " + av_error_text(err));
    if (m.draining) {
      m.done = true;
      break;
    }
    // Feed the decoder the next packet of our stream.
    for (;;) {
      err = av_read_frame(m.fmt, m.packet);
      if (err < 0) {
        avcodec_send_packet(m.ctx, nullptr);
        m.draining = true;
        break;
      }
      if (m.packet->stream_index == m.stream) {
        err = avcodec_send_packet(m.ctx, m.packet);
        av_packet_unref(m.packet);
        if (err < 0 && err != AVERROR(EAGAIN))
          throw InputError(m.path, "corrupt video: " + av_error_text(err));
        break;
      }
      av_packet_unref(m.packet);
    }
  }
  return std::nullopt;
}

int VideoReader::width() const {
  return impl_->ctx->width;
}
int VideoReader::height() const {
  return impl_->ctx->height;
}
double VideoReader::fps() const {
  const AVRational r = impl_->fmt->streams[impl_->stream]->avg_frame_rate;
  return r.den > 0 ? av_q2d(r) : 0.0;
}
std::string VideoReader::codec() const {
  return avcodec_get_name(impl_->ctx->codec_id);
}
std::string VideoReader::colour_tags() const {
  const AVCodecParameters* p = impl_->fmt->streams[impl_->stream]->codecpar;
  auto name = [](const char* n) { return std::string(n ? n : "unknown"); };
  return name(av_color_primaries_name(p->color_primaries)) + "/" +
         name(av_color_transfer_name(p->color_trc)) + "/" +
         name(av_color_space_name(p->color_space)) + "/" +
         name(av_color_range_name(p->color_range));
}
bool VideoReader::last_was_keyframe() const {
  return impl_->keyframe;
}

}  // namespace inkflow
