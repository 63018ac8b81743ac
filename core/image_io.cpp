#include "core/image_io.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace inkflow {
namespace {
cv::Mat read_image(const std::string& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "is a folder, expected an image file");
  cv::Mat img;
  try {
    img = cv::imread(path, flags);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty())
    throw InputError(path, "cannot be read as an image (corrupt or unsupported format)");
  return img;
}
}  // namespace

cv::Mat read_image_bgr(const std::string& path) {
  return read_image(path, cv::IMREAD_COLOR);
}
cv::Mat read_image_gray(const std::string& path) {
  return read_image(path, cv::IMREAD_GRAYSCALE);
}

void write_image(const std::string& path, const cv::Mat& image) {
  write_atomically(path, [&](const std::string& tmp) {
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, image);
    } catch (const cv::Exception& e) {
      throw InputError(path, std::string("could not be written: ") + e.what());
    }
    if (!ok) throw InputError(path, "could not be written (unknown image format?)");
  });
}

}  // namespace inkflow
