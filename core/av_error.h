// FFmpeg's error codes as text (for core/video_writer.cpp and
// core/video_reader.cpp; not a public header of the library's users).
#pragma once

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace inkflow {

/// av_strerror's text for an FFmpeg error code.
inline std::string av_error_text(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof(buf));
  return buf;
}

}  // namespace inkflow
