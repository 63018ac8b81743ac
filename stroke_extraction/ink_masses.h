// Separating large ink masses (rocks, banks, seals) from strokes by width and area.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/options_schema.h"
#include "core/stroke.h"

namespace inkflow {

struct InkMassOptions {
  double max_stroke_width = 20.0;  ///< ink thicker than this (pixels) belongs to a mass
  double min_mass_area =
      300.0;       ///< smaller thick blobs stay strokes (a pressed brush tip), pixels^2
  int margin = 2;  ///< pixels around a mass removed from the stroke mask
  /// A thick blob at least this many times longer (minimum-area rectangle's long
  /// side) than its mean thickness (area / length) is a broad wash stroke, not a
  /// mass, unless it touches the edge of the flow region (a bank does). 0 = never.
  double wash_elongation = 6.0;
  double max_wash_width = 70.0;  ///< wash strokes are never thicker than this, pixels
  /// A thick blob whose ink streaks along its length is a wash band at
  /// streak_elongation instead of wash_elongation: the streak is
  /// (G_across - G_along) / (G_across + G_along), the density gradient's energy
  /// across and along the blob's long axis inside it (a brush drawn along the
  /// water leaves streaks; a rock's texture strokes do not). Streaky blobs
  /// within max_stroke_width / 2 of each other are judged as one band, so that
  /// a band whose ink thins at a neck stays one. Needs the density; 0 = off.
  double min_streak = 0.5;
  double streak_elongation = 3.0;  ///< the elongation a streaky band needs
  /// Wash bands joined to a mass by their ink (a lake's bands laid along a
  /// rock's foot) are peeled off it: the mass's pixels where the density
  /// streaks along one direction at least this strongly (the coherence of
  /// the structure tensor over max_stroke_width / 2, at each pixel and over
  /// the piece), in pieces of at least min_mass_area that are
  /// streak_elongation times longer than thick along their lines, become wash
  /// strokes. Needs the density; 0 = off.
  double peel_streak = 0.6;
  /// A peeled band has open paper along it: at least this fraction of the
  /// ring max_stroke_width / 2 + 2 px round it is paper (a streaky stratum
  /// inside a rock, ink all round, stays the rock's).
  double peel_paper = 0.2;
  /// Gaussian of the density before its gradient is taken for the streak and
  /// the peeling's structure tensor, pixels; a blob's streak is read inside it
  /// eroded by 8 / 3 of this (4 px at 1.5). A length like the others: on a
  /// scan at 2 times (extraction.scale 2) the fixed 1.5 px blur read the
  /// finer brush grain across Lan Ying's right-hand lake's top band, which
  /// stayed part of the hill's mass (51 % of the painted water moving as
  /// strokes; 54 % with it scaled).
  double gradient_sigma = 1.5;
  /// A mass's outline runs where its ink's density falls to this fraction of
  /// its median (the half-coverage edge; the outermost 2 px only), when the
  /// density is given. 0 = the ink mask's own edge.
  double edge_fraction = 0.5;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("max_stroke_width", max_stroke_width,
      {"px", Range::above(0), "ink thicker than this belongs to a mass"});
    v("min_mass_area", min_mass_area,
      {"px^2", Range::at_least(0), "smaller thick blobs stay strokes (a pressed brush tip)"});
    v("margin", margin,
      {"px", Range::between(0, 100), "pixels round a mass removed from the stroke mask"});
    v("wash_elongation", wash_elongation,
      {"", Range::at_least(0),
       "a thick blob this many times longer than thick is a wash stroke, unless it touches the "
       "region's edge (0 = never)"});
    v("max_wash_width", max_wash_width,
      {"px", Range::at_least(0), "wash strokes are never thicker than this"});
    v("min_streak", min_streak,
      {"", Range::between(0, 1),
       "a thick blob whose density streaks along its length this strongly is judged a wash "
       "band at streak_elongation (0 = off)"});
    v("streak_elongation", streak_elongation,
      {"", Range::at_least(0), "the elongation a streaky wash band needs"});
    v("peel_streak", peel_streak,
      {"", Range::between(0, 1),
       "parts of a mass whose density streaks along its lines this strongly are peeled off as "
       "wash bands (0 = off)"});
    v("peel_paper", peel_paper,
      {"", Range::between(0, 1),
       "a peeled band has at least this fraction of paper in the ring round it"});
    v("gradient_sigma", gradient_sigma,
      {"px", Range::between(0.3, 20),
       "Gaussian of the density before the gradient of the streak and the peeling"});
    v("edge_fraction", edge_fraction,
      {"", Range::between(0, 1),
       "a mass's outline runs where its density falls to this fraction of its median (0 = the "
       "ink mask's edge)"});
  }
};

struct InkMasses {
  std::vector<InkMass> masses;  ///< outlines in the mask's pixel frame
  cv::Mat mass_mask;            ///< CV_8UC1, 255 inside masses
  cv::Mat stroke_mask;          ///< the input mask with masses (and margin) removed
  /// Broad wash strokes: one CV_8UC1 mask each (255 = the band's ink), removed
  /// from stroke_mask like masses and fitted by fit_wash_stroke.
  std::vector<cv::Mat> wash_bands;
};

/// Splits an ink mask into masses and strokes. A mass is the morphological
/// opening of the ink by a disc of diameter max_stroke_width (the ink where such
/// a disc fits), kept when its area is at least min_mass_area. Elongated thick
/// blobs lying wholly inside the domain are broad wash strokes (the soft bands
/// of a lake, TVCG 2016 Sec. 4.2: "both are strokes"), returned in wash_bands.
/// ink_mask: CV_8UC1 (255 = ink); domain: CV_8UC1 of the same size (255 = flow
/// region) or empty for the whole image. density: CV_32F ink density in
/// [0, 1] of the same size, or empty; given, each mass's outline is trimmed
/// to its half-density edge (edge_fraction), while the stroke mask still
/// loses the whole mass. Pixel frame of the inputs.
InkMasses find_ink_masses(const cv::Mat& ink_mask, const InkMassOptions& options = {},
                          const cv::Mat& domain = {}, const cv::Mat& density = {});

}  // namespace inkflow
