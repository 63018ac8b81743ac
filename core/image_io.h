// Reading raster images (OpenImageIO: PNG, JPEG, 8/16-bit and float TIFF,
// tiled or not; embedded matrix/TRC ICC profiles converted to sRGB; EXIF
// orientation applied) and writing them (OpenCV), with errors naming the file.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace inkflow {

/// Reads an image as 8-bit sRGB colour (CV_8UC3, BGR), whatever its bit
/// depth; grey images are replicated, alpha is dropped. It is read in bands
/// of rows, so it needs little more than its 8-bit size in memory. Throws
/// InputError naming path when it is missing, unreadable, corrupt or empty.
cv::Mat read_image_bgr(const std::string& path);
/// Reads an 8-bit single-channel image (CV_8UC1). Same errors as read_image_bgr.
cv::Mat read_image_gray(const std::string& path);
/// Writes an image atomically (format from the extension). Throws InputError on failure.
void write_image(const std::string& path, const cv::Mat& image);

}  // namespace inkflow
