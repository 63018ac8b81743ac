// Reading and writing raster images (OpenCV), with errors naming the file.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace inkflow {

/// Reads an 8-bit colour image (CV_8UC3, BGR). Throws InputError naming path
/// when it is missing, unreadable, corrupt or empty.
cv::Mat read_image_bgr(const std::string& path);
/// Reads an 8-bit single-channel image (CV_8UC1). Same errors as read_image_bgr.
cv::Mat read_image_gray(const std::string& path);
/// Writes an image atomically (format from the extension). Throws InputError on failure.
void write_image(const std::string& path, const cv::Mat& image);

}  // namespace inkflow
