// Choosing extraction.scale for a scan finer than the development scans
// (issue 11: the same painting scanned at 1.5 or 2 times moved 0.38 or 0.23
// of its painted water at scale 1, against 0.71 at its own size).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "app/pipeline/animation_pipeline.h"
#include "core/progress.h"
#include "core/project.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow::pipeline {

/// How init chooses the scan's scale when none is given.
struct ScanScaleOptions {
  /// The scales tried, in increasing order; 1 must be first.
  std::vector<double> candidates{1.0, 1.5, 2.0, 3.0};
  /// A larger scale is taken only when its water strokes cover at least this
  /// many times the area they cover at scale 1.
  double min_gain = 1.25;
  /// ... and only when at scale 1 the water strokes already cover at least
  /// this fraction of the water's segmented ink: water drawn in lines (Lan
  /// Ying's lake: 0.52-0.86 at 0.75-2 times its size), or else when at each
  /// of two or more steps they cover a larger share of it, at least this
  /// (Lan Ying's lake at 3 times: 0.38 at 1, then 0.62, 0.77, 0.92). Water
  /// painted as a net, whose few strokes come and go with the scale (Wang
  /// Ximeng's lake: 0.07-0.33 turned, mirrored or rescaled), or left blank
  /// keeps scale 1, unless its strokes cover this much at a scale below 1 (a
  /// line drawing scanned coarse: Lan Ying's lake at 0.6 times, below).
  double min_cover = 0.4;
  /// Scales below 1 tried when no larger one is taken (a scan coarser than
  /// the development scans: a museum's web image), each of them: the water
  /// strokes' area against scale is no clean hill below 1 (Lan Ying's lake
  /// at 0.75 times: 17230, 17075, 21352 px^2 at 1, 0.9, 0.8). Empty = none.
  std::vector<double> below{0.9, 0.8};
  /// The best of them is taken when its water strokes cover at least this
  /// many times scale 1's area, and min_cover of the water's ink there (a
  /// net's or a blank river's few strokes do not: Wang Ximeng's lake at 2
  /// times covers 2.1 times the area at 0.8, 0.13 of its ink at 1). Lan
  /// Ying's lake: 1.24 at 0.75 times (0.8) and 2.15 at 0.6 times (0.8), but
  /// 1.02 at its own size, 1.12 with the rectangle 40 or 60 px larger and
  /// 1.14 at 0.9 times (0.9): below 1.2 the measure does not tell a coarser
  /// scan from a larger rectangle, so 0.9 times keeps scale 1.
  double min_gain_below = 1.2;
  /// Water painted as a net too faint to split keeps scale 1 with no more
  /// extractions: where at scale 1 the water's segmented ink covers at most
  /// this share of it (the identification's ink_fraction), the lines on it
  /// are a bank's strata and reed lines, not ripples, and more of them found
  /// at another scale says nothing of the scan's. Wang Ximeng's lake seen
  /// further right (wangximeng_marsh) at 0.75 times: ink 0.096, its flats'
  /// strata covered 0.75 of the water's ink, so it climbed to scale 3 and
  /// 0.93 of the moving ink lay off the water (0.66 at scale 1), 0.18 of its
  /// painted water moving (0.65). Lan Ying's lake, drawn in lines, has 0.34
  /// at its own size, 0.18 and 0.16 scanned at 2 and 3 times (its wide bands
  /// are masses at scale 1, outside the water): the margin for a finer scan
  /// of lines is that. Water told painted by the net round its strokes alone
  /// (StrokeWater::painted_near_strokes: lines on paper, the whole water's
  /// net under extraction.water.net_structure) is no net and climbs: Lan
  /// Ying's whole scan at 2 times with the rectangle round its lake and bare
  /// river reads ink 0.050 there, its lines covering 0.48 of it.
  /// Negative = extraction.water.strata_ink (0.1); 0 = off.
  double faint_net_ink = -1;
  /// Where scale 1 tells no water stroke and the water blank (not a net moved
  /// as a texture: Wang Ximeng's lake and marsh at scale 2 read lines, 0.71
  /// and 0.63 of their ink, that are the net's meshes grown into blobs) but
  /// its segmented ink covers more than blank_probe_ink of it (it is not bare
  /// paper), the scan may be
  /// so fine that its wide bands are ink masses at scale 1 and the water is
  /// told blank (Lan Ying's whole scan at twice its size, the rectangle round
  /// its lake and river: ink 0.050, no water stroke at 1, its 24 at 2). It is
  /// extracted once more at blank_probe_scale (one of candidates), and when
  /// the water is told painted there and its water strokes cover min_cover
  /// of its ink, that scale is taken and the climb goes on from it while the
  /// area grows and the cover stays min_cover. 0 = off. (0.02 is the
  /// identification's own "inked": less is paper.)
  double blank_probe_ink = 0.02;
  /// ... and at most this share (water told blank with more ink is a
  /// marsh's strata: Zhao Mengfu's flats, 0.23-0.26 of their water, re-levelled
  /// read lines at scale 2 and 0.91-0.94 of the moving ink lay off the
  /// water). 0.15 lies between them and the fine scans' lakes told blank
  /// (Lan Ying's lake and river twice as fine, cut 1920 x 800 as JPEG 92:
  /// 0.101, over the 0.1 this bound first borrowed from strata_ink).
  /// Negative = extraction.water.strata_ink (0.1).
  double blank_probe_max_ink = 0.15;
  double blank_probe_scale = 2.0;  ///< the scale looked at
};

/// What was tried and what was chosen.
struct ScanScaleChoice {
  double scale = 1;  ///< the one chosen
  double area = 0;   ///< the area its water strokes cover (px^2)
  /// The strokes and the water found at it (strokes_and_water).
  StrokeWater result;
  /// Per candidate tried (ScanScaleOptions::candidates' order, up to where
  /// the climb stopped): the area the water strokes cover (sum of length x
  /// mean width, px^2, painting pixels).
  std::vector<double> stroke_area;
  /// Per ScanScaleOptions::below tried (none when a larger scale was taken
  /// or scale 1 tells no water stroke): the area its water strokes cover.
  std::vector<double> below_area;
  /// At scale 1: the water's segmented ink, px^2, and the share of it the
  /// water strokes cover (stroke_area[0] / ink_area).
  double ink_area = 0, cover = 0;
  /// At scale 1: the water's segmented ink over its pixels (StrokeWater::ink_fraction).
  double ink_fraction = 0;
  /// At scale 1: the water told painted by the net round its strokes alone
  /// (StrokeWater::painted_near_strokes).
  bool painted_near_strokes = false;
  /// When scale 1 told no water stroke and blank_probe_scale was looked at:
  /// its water strokes' area (px^2) and the share of the water's ink they
  /// cover; else -1.
  double probe_area = -1, probe_cover = -1;
};

/// Chooses extraction.scale (ExtractOptions::scale) for a scan whose
/// resolution is not known: extracts the strokes and tells the water at each
/// candidate scale (strokes_and_water, the project's regions, direction and
/// water polygons; base's other options). Where scale 1 tells no water
/// stroke it keeps 1, unless the water holds ink and at blank_probe_scale its
/// strokes are lines (then it climbs from there); where the water is a net too
/// faint to split (faint_net_ink), it keeps 1. Else it climbs
/// from scale 1 to the next candidate while the water strokes cover more area, and keeps the scale
/// it stops at when its area is at least min_gain times scale 1's: a scan's area against scale is
/// one hill (Lan Ying's lake at 2x: 41201, 107348, 156863, 110530 px^2 at 1, 1.5, 2, 3). That is
/// the climb where scale 1's strokes cover min_cover of the water's segmented ink (lines). Where
/// they do not (a net, or a scan so fine that its wide bands become masses at scale 1), each step
/// must also cover a larger share of the ink, at least min_cover, and only a climb of two steps or
/// more is kept. When no larger scale is kept, each of below is tried and the one whose water
/// strokes cover the most is kept when that is at least min_gain_below times scale 1's and
/// min_cover of the water's ink there (a coarser scan drawn in lines); else scale 1. Lengths (the
/// widest stroke, the wash, the family and side distances) suit a scan of about 2400 px across a
/// scroll section; on a finer scan the wide wash bands become ink masses and the water's strokes
/// stay still, and at the right scale they are found again. project: as init writes it, with no
/// cached strokes; painting: CV_8UC3 BGR; regions: in painting pixels.
/// Runs the extraction once per candidate (its progress on progress).
ScanScaleChoice choose_scan_scale(const Project& project, const std::string& project_path,
                                  const cv::Mat& painting, const FlowRegions& regions,
                                  const ExtractOptions& base, ProgressSink& progress,
                                  const ScanScaleOptions& options = {});

}  // namespace inkflow::pipeline
