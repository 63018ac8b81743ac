// A box grown by a margin on every side and kept inside an image: the room
// a crop needs round what it looks at (a blur's reach, a dilation's radius)
// so that inside the box it computes what the whole image would.
#pragma once

#include <opencv2/core.hpp>

namespace inkflow {

/// box (pixels, origin top-left, y down) grown by pad pixels on each side
/// (pad >= 0), intersected with the image of the given size; empty when box
/// lies off the image.
inline cv::Rect padded_box(const cv::Rect& box, int pad, cv::Size image) {
  return cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
         cv::Rect(0, 0, image.width, image.height);
}

}  // namespace inkflow
