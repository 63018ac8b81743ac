// The hand-labelled set of real paintings (tests/data/real): crops of public-
// domain scans, each with its water drawn by hand as polygons, the ink that
// is not water (sandbars, banks), objects in the water (boats, figures:
// their ink is not water, the water round them is), places left out of the
// score (ambiguous marsh or mist), the rectangle a user would plausibly type and the flow
// direction. Scoring is at the level of ink: every pixel's ink density
// (compute_ink_density) above the paper's noise counts by its density.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow::test {

struct RealPainting {
  std::string name;   ///< file stem, e.g. "lanying_lake"
  std::string image;  ///< path of the crop
  std::string kind;   ///< what its water is like
  Rect rect;          ///< the user's generous rectangle
  Vec2 direction;     ///< the flow direction a user would give
  cv::Mat painting;   ///< CV_8UC3
  cv::Mat water;      ///< CV_8UC1, 255 = labelled water (not_water and dont_care removed)
  cv::Mat land;       ///< CV_8UC1, 255 = inside rect, neither water nor dont_care
  cv::Mat ink;        ///< CV_32F ink weight: density above the paper's noise, else 0
  /// The water is left as bare paper or silk (liubai): nothing painted on
  /// it should move. Its "ink" is the silk's stains and grain.
  bool blank = false;
  /// Hand-traced centrelines of painted water strokes (may be empty).
  std::vector<Polyline> water_strokes;
};

/// Fraction of the hand-traced water strokes' length lying within reach
/// pixels of moving's non-zero pixels (0 when none are traced).
double traced_strokes_moving(const RealPainting& p, const cv::Mat& moving, double reach = 3);

/// Folder of the labelled set (tests/data/real under the source tree).
std::string real_set_dir();
/// The names of the set's paintings, sorted.
std::vector<std::string> real_set_names();
/// Loads one painting and its labels.
RealPainting load_real_painting(const std::string& name);

/// Scores p as if the user had typed rect instead of the label's rectangle:
/// the land becomes what lies inside rect and is neither water nor the
/// label's dont_care, and the water outside rect (which cannot move) leaves
/// the score. rect is clipped to the painting; painting pixels.
void use_rectangle(RealPainting& p, const Rect& rect);
/// The label's rectangle grown by by pixels on every side (shrunk when
/// negative), clipped to the painting.
Rect grown_rectangle(const RealPainting& p, int by);

/// p as if scanned at scale times its resolution: the painting resampled
/// (area when shrinking, cubic when enlarging), labels and rectangle scaled,
/// the ink weight recomputed from the resampled painting.
void rescale(RealPainting& p, double scale);

/// p turned quarters times 90 degrees clockwise (y down): painting, labels,
/// rectangle, direction and traced strokes. The method has no favoured axis,
/// so the figures should hold (a vertical river, a painting hung sideways).
void rotate_quarter(RealPainting& p, int quarters);
/// p mirrored left to right: painting, labels, rectangle, direction, strokes.
void mirror(RealPainting& p);
/// p's painting re-levelled: 255 (offset + gain (in / 255)^gamma) per channel
/// (a paler, flatter or darker scan); the labels keep the original's ink.
void relevel(RealPainting& p, double offset, double gain, double gamma);

/// The variations a developer asks for in the environment, applied in this
/// order: REAL_LEVELS=offset,gain[,gamma] (relevel), REAL_SCALE=s (rescale), REAL_DIRECTION=x,y
/// (the flow direction), REAL_GROW=k (the rectangle grown by k px), REAL_FLIP=1 (mirror),
/// REAL_ROTATE=90|180|270 (rotate_quarter), REAL_JPEG=q (the scan re-encoded as
/// JPEG at quality q, after the others: a web image's 8x8 blocks). How much the figures depend on
/// what a user types, on the scan's size and on its orientation (README,
/// Known limits).
void apply_variations(RealPainting& p);

/// Writes the painting and a project for it (its rectangle and direction,
/// its "extraction" section extraction, every other parameter at its
/// default) into a temporary folder named after tag and the painting;
/// returns the project file's path. REAL_EXTRACT='{...}' in the environment
/// replaces extraction (an experiment: '{"scale": 1.5}' with REAL_SCALE=1.5).
std::string write_real_project(const RealPainting& p, const std::string& tag,
                               const nlohmann::json& extraction = nlohmann::json::object());

/// Ink-level scores of what moves. moving: CV_8UC1 painting-sized, 255 where
/// the painting's ink moves (moving strokes' painted flesh, texture-animated water).
struct RealScore {
  double moving_ink = 0;             ///< total ink weight that moves (land + water)
  double off_water_fraction = 0;     ///< moving ink on land / all moving ink (0 when none moves)
  double water_ink = 0;              ///< ink weight of the labelled water
  double water_moving_fraction = 0;  ///< moving water ink / water ink (0 when no water ink)
};
/// Sum of ink (RealPainting::ink, CV_32F) over the non-zero pixels of mask (CV_8UC1, its size).
double ink_over(const cv::Mat& ink, const cv::Mat& mask);
RealScore score_moving_ink(const RealPainting& p, const cv::Mat& moving);

}  // namespace inkflow::test
