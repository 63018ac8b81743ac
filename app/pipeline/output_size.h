// The size of a rendered output (video, frames) for a painting and an asked
// size, keeping the painting's aspect ratio: fitted inside the asked size and
// either padded to it or left at the fitted size, never stretched.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace inkflow::pipeline {

/// How a painting goes into an asked output size.
enum class FitMode {
  kPad,  ///< output exactly the asked size; the fitted painting centred on bars
  kFit,  ///< output the fitted painting's own size (<= the asked size)
};

/// Where the painting lies in an output frame.
struct OutputFrame {
  cv::Size frame;    ///< the output's size, pixels
  cv::Rect content;  ///< the painting's rectangle inside it (origin top-left, y down)
};

/// The output frame for a painting of painting pixels. asked: the user's
/// --size, or none for the painting's own size capped at max_width wide
/// (aspect kept). even: round sizes down to even numbers (H.264/VP9 need
/// them). The painting is scaled by the largest factor that fits; both
/// dimensions of content are at least 2 pixels.
OutputFrame output_frame(const cv::Size& painting, const std::optional<cv::Size>& asked,
                         FitMode mode, bool even, int max_width = 1920);

/// image (content.size()) placed into a frame of frame.frame on bars of colour pad.
/// Returns image itself when it fills the frame.
cv::Mat place_in_frame(const cv::Mat& image, const OutputFrame& frame,
                       const cv::Scalar& pad = cv::Scalar(0, 0, 0));

}  // namespace inkflow::pipeline
