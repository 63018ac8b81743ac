// Separating large ink masses (rocks, banks, seals) from strokes by width and area.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/stroke.h"

namespace inkflow {

struct InkMassOptions {
  double max_stroke_width = 20.0;  ///< ink thicker than this (pixels) belongs to a mass
  double min_mass_area =
      300.0;       ///< smaller thick blobs stay strokes (a pressed brush tip), pixels^2
  int margin = 2;  ///< pixels around a mass removed from the stroke mask
};

struct InkMasses {
  std::vector<InkMass> masses;  ///< outlines in the mask's pixel frame
  cv::Mat mass_mask;            ///< CV_8UC1, 255 inside masses
  cv::Mat stroke_mask;          ///< the input mask with masses (and margin) removed
};

/// Splits an ink mask into masses and strokes. A mass is the morphological
/// opening of the ink by a disc of diameter max_stroke_width (the ink where such
/// a disc fits), kept when its area is at least min_mass_area.
InkMasses find_ink_masses(const cv::Mat& ink_mask, const InkMassOptions& options = {});

}  // namespace inkflow
