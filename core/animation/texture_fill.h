// A texture-true background behind moving strokes (TVCG 2016 Sec. 5.5: the
// painting with its flow strokes removed). Smooth inpainting (Telea) leaves
// pale smudges where the paper's or silk's grain used to be; here the tone
// is the hole's boundary's, carried across it by a push-pull pyramid and
// low-passed over the paper, and the grain (the painting minus its
// low-pass) is copied from nearby clean paper, tile by tile, at an offset
// searched so that the source holds neither the hole nor ink, its strength
// matched to the paper round the hole.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace inkflow {

struct TextureFillOptions {
  int tone_ring = 3;         ///< the tone comes from a ring this wide round the hole, pixels
  double grain_sigma = 5.0;  ///< Gaussian that splits tone from grain, pixels
  int tile = 16;             ///< hole pixels share a source offset per tile this size, pixels
  double min_offset = 12.0;  ///< source offsets searched from this radius, pixels
  double max_offset = 96.0;  ///< ... to this, pixels
  std::uint64_t seed = 1;    ///< the search order of offsets
  /// The copied grain is scaled so that the hole's texture energy
  /// (texture_energy) matches the paper's round it (a ring 2-8 px out,
  /// less ink), by at least 1 and at most this. 1 = copied as it is.
  double max_grain_gain = 2.0;
};

/// Fills hole in painting (CV_8UC3 BGR) keeping the paper's grain.
/// hole: CV_8UC1 of the painting's size, non-zero = fill; ink: optional
/// CV_8UC1 of that size, non-zero = ink, never a grain source. Returns the
/// painting with the hole filled (pixels outside the hole unchanged), never
/// darker than the painting (lifting ink only lightens; the renderer's ink
/// ratio painting / background then never exceeds 1).
cv::Mat texture_fill(const cv::Mat& painting, const cv::Mat& hole, const cv::Mat& ink = cv::Mat(),
                     const TextureFillOptions& options = {});

/// Local texture energy of a grey version of image: the standard deviation
/// of image minus its Gaussian low-pass (sigma pixels) over mask's non-zero
/// pixels. The measure of issue 11 item 4.
double texture_energy(const cv::Mat& image, const cv::Mat& mask, double sigma = 2.5);

}  // namespace inkflow
