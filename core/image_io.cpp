#include "core/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/icc_profile.h"

namespace inkflow {
namespace {

/// Rows read at a time: the 8-bit result plus one band of float rows is all
/// a read holds, whatever the file's bit depth.
constexpr int kBandRows = 64;

/// The EXIF orientation (1..8) applied, as a viewer shows the image.
cv::Mat apply_orientation(cv::Mat img, int orientation) {
  cv::Mat out;
  switch (orientation) {
    case 2:
      cv::flip(img, out, 1);
      return out;
    case 3:
      cv::rotate(img, out, cv::ROTATE_180);
      return out;
    case 4:
      cv::flip(img, out, 0);
      return out;
    case 5:
      cv::transpose(img, out);
      return out;
    case 6:
      cv::rotate(img, out, cv::ROTATE_90_CLOCKWISE);
      return out;
    case 7:
      cv::transpose(img, out);
      cv::rotate(out, out, cv::ROTATE_180);
      return out;
    case 8:
      cv::rotate(img, out, cv::ROTATE_90_COUNTERCLOCKWISE);
      return out;
    default:
      return img;
  }
}

/// Reads any image OpenImageIO reads (PNG, JPEG, 8/16-bit and float TIFF,
/// tiled or not, ...) as 8-bit BGR (CV_8UC3) or grey (CV_8UC1), with an
/// embedded matrix/TRC ICC profile converted to sRGB.
cv::Mat read_image(const std::string& path, bool grey) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "is a folder, expected an image file");
  auto in = OIIO::ImageInput::open(path);
  if (!in)
    throw InputError(
        path, "cannot be read as an image (corrupt or unsupported format): " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  const int W = spec.width, H = spec.height, nc = spec.nchannels;
  if (W <= 0 || H <= 0 || nc <= 0) throw InputError(path, "is an empty image");
  if (static_cast<double>(W) * H > 2.0e9)
    throw InputError(path, "is " + std::to_string(W) + "x" + std::to_string(H) +
                               ": larger than inkflow reads (2 gigapixels)");
  // Colour channels: grey (1 or grey + alpha) or the first three.
  const int colour = nc >= 3 ? 3 : 1;
  std::optional<IccToSrgb> icc;
  if (const OIIO::ParamValue* p = spec.find_attribute("ICCProfile");
      p && p->type().basetype == OIIO::TypeDesc::UINT8) {
    const auto* data = static_cast<const unsigned char*>(p->data());
    const std::vector<unsigned char> bytes(data, data + p->type().numelements() * p->nvalues());
    if (auto prof = parse_icc_profile(bytes); prof && prof->grey == (colour == 1))
      icc.emplace(*prof);
  }
  cv::Mat out(H, W, grey ? CV_8UC1 : CV_8UC3);
  // Bands of whole tile rows for tiled files, of kBandRows scanlines else.
  const bool tiled = spec.tile_width > 0 && spec.tile_height > 0;
  const int band_rows =
      tiled ? spec.tile_height * std::max(1, kBandRows / spec.tile_height) : kBandRows;
  std::vector<float> band(static_cast<std::size_t>(W) * band_rows * nc);
  std::vector<float> rgb(static_cast<std::size_t>(W) * 3);
  for (int y0 = 0; y0 < H; y0 += band_rows) {
    const int y1 = std::min(H, y0 + band_rows);
    bool ok = true;
    if (tiled) {
      ok = in->read_tiles(0, 0, spec.x, spec.x + W, spec.y + y0, spec.y + y1, spec.z,
                          spec.z + std::max(1, spec.depth), 0, nc, OIIO::TypeDesc::FLOAT,
                          band.data());
    } else {
      for (int y = y0; y < y1 && ok; ++y)
        ok = in->read_scanline(spec.y + y, spec.z, OIIO::TypeDesc::FLOAT,
                               band.data() + static_cast<std::size_t>(y - y0) * W * nc);
    }
    if (!ok) throw InputError(path, "cannot be read as an image (corrupt): " + in->geterror());
    for (int y = y0; y < y1; ++y) {
      const float* row = band.data() + static_cast<std::size_t>(y - y0) * W * nc;
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < 3; ++c) rgb[3 * x + c] = row[x * nc + (colour == 3 ? c : 0)];
      if (icc) icc->convert(rgb.data(), W);
      uchar* o = out.ptr<uchar>(y);
      auto byte = [](float v) {
        return static_cast<uchar>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
      };
      for (int x = 0; x < W; ++x) {
        const float r = rgb[3 * x], g = rgb[3 * x + 1], b = rgb[3 * x + 2];
        if (grey) {
          o[x] = colour == 1 ? byte(r) : byte(0.299f * r + 0.587f * g + 0.114f * b);
        } else {
          o[3 * x] = byte(b), o[3 * x + 1] = byte(g), o[3 * x + 2] = byte(r);
        }
      }
    }
  }
  in->close();
  return apply_orientation(out, spec.get_int_attribute("Orientation", 1));
}
}  // namespace

cv::Mat read_image_bgr(const std::string& path) {
  return read_image(path, false);
}
cv::Mat read_image_gray(const std::string& path) {
  return read_image(path, true);
}

void write_image(const std::string& path, const cv::Mat& image) {
  // Encoded in memory, then written with every write and the close checked
  // (cv::imwrite does not report a full disk).
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(std::filesystem::path(path).extension().string(), image, bytes);
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("could not be encoded: ") + e.what());
  }
  if (!ok) throw InputError(path, "could not be encoded (unknown image format?)");
  write_atomically(path, [&](const std::string& tmp) {
    write_bytes_checked(tmp, bytes.data(), bytes.size(), path);
  });
}

}  // namespace inkflow
