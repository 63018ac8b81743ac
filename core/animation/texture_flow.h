// Texture-level water motion for ripple textures that cannot be split into
// single strokes (issue 11 item 2: Chinese painters' fish-scale and net
// waves, JPEG-blocked scans): inside the water, the painting's own texture
// (its darkening of the paper tone, a ratio) is carried along the flow field
// by two phases of a flow map, each displaced by u (t - P/2) over its period
// P and weighted by a triangle peaking at zero displacement; the blend keeps
// the texture's contrast (its deviation from the local mean is divided by
// sqrt(wA^2 + wB^2)). Frame 0 is the painting exactly (phase A undisplaced at
// full weight); with a loop, P divides the loop so it closes. The motion
// fades to nothing at the water's edge, so no land ink is pulled in and the
// edge never tears.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "core/field/flow_grid.h"
#include "core/options_schema.h"

namespace inkflow {

/// Every length here (px) is on the scan as the extraction's are: the
/// animation multiplies them by the project's extraction.scale (as given
/// here, scaled when used).
struct TextureFlowOptions {
  /// "auto": on when the water is painted, not left blank (its bare paper
  /// shows a ripple net, net_structure; with that off, at least min_strokes
  /// water strokes move) and the moving strokes cover less than auto_below
  /// of the water's ink (the rest is a texture of ripples extraction could
  /// not split); "on"; "off".
  std::string mode = "auto";
  double auto_below = 0.8;
  int min_strokes = 3;
  double period = 150;        ///< frames of one phase's cycle
  double edge = 16;           ///< pixels over which the motion fades in from the water's edge
  double tone_sigma = 10;     ///< Gaussian of the paper tone under the texture, pixels
  double contrast_sigma = 6;  ///< Gaussian of the local mean the contrast is kept about, pixels
  /// The texture moves only where the painting's structure runs along the
  /// flow (ripple lines and nets; not the bare paper of sky and mist):
  /// along_flow_structure above this, [-1, 1]. Off by default: on ripple
  /// nets it leaves moving patches beside still ones.
  double min_structure = -1;   ///< -1 = off (everywhere in the water)
  double structure_sigma = 8;  ///< Gaussian of that measure, pixels
  /// The texture stays still within this of the land (the estimated water's
  /// edge), pixels: a shore's and a rock's unextracted fringe ink belongs to
  /// them, and the estimate's edge is least sure where a bank's strata run
  /// along the flow like ripples. But at most shore_share of the water's
  /// local half-width (the largest distance to the land in a square of
  /// half-side twice the margin round the pixel), so a narrow river still moves along its middle;
  /// and an island (a piece of land smaller than a disc of shore_margin's radius, standing in the
  /// water: a boat, a stake, a rock) keeps a still ring of only island_margin, so it does not
  /// freeze a disc of the lake. On the labelled real set (24 / 0.7 / 12 against 12 everywhere)
  /// moving ink off the water went from 8.8% to 8.5% (Lan Ying) and 8.9% to 4.9% (Wang Ximeng: a
  /// spit's tapering strata and the silk between them) for 2.4 and 3.4
  /// points of the painted water's ink moving. 0 = off.
  double shore_margin = 24;
  double shore_share = 0.7;
  double island_margin = 12;
  /// The texture stays still within this of a still stroke lying in the
  /// water, pixels: the ink round its skeletal flesh belongs to it (a boat's
  /// mast and the fringe of its hull, a refused line's soft edge), and the
  /// texture drifted it off the stroke. On the labelled real set (4 px
  /// against none) Wang Ximeng's moving ink off the water went from 3.5 % to
  /// 2.8 % (its boats' ink moving 53 -> 26 units) for 0.7 points of its
  /// painted water's ink moving; over the sweep of rectangles, levels,
  /// scales and mirroring 0.6-1.6 points less off the water in each of 11
  /// variations for 0.6-1.1 points of painted water; Lan Ying's figures
  /// within 0.22 points. 0 = off.
  double still_margin = 4;
  /// The texture stays still within this of the flow region's edge, pixels:
  /// a user's rectangle is no shore, but it often runs through sky or mist
  /// left as bare paper beside the water. 0 = off.
  double region_margin = 12;
  /// The paper within this of the land is left out of the net test below
  /// (the shore's fringe ink is not the water's net), pixels.
  double net_margin = 12;
  /// The texture moves only in pieces of water (connected parts of its
  /// domain) that come within this of a moving water stroke, pixels: paper
  /// cut off from every painted ripple (a corner of sky between rocks and
  /// trees) stays still. On the labelled real set 60 px took moving ink off
  /// the water from 10.7% to 8.8% (Lan Ying) and 13.7% to 12.2% (Wang
  /// Ximeng) for 0.2 and 0.0 points of the painted water's ink moving (20 px
  /// gave the same; 150 px 12.6% on Wang Ximeng). 0 = off.
  double support_reach = 60;
  /// Whether the water is painted: "auto" is on only where the water's bare
  /// paper (net_structure: the water less its ink and less net_margin round
  /// the land) has structure along the flow, its along_flow_structure at
  /// net_sigma averaging at least this. A ripple net too faint to split into
  /// strokes (a blue-green lake's fine net on a JPEG-blocked scan) has it; bare
  /// paper and silk are isotropic. A piece of water of at least net_piece of
  /// the domain's area (a lake, not a gap between rocks) whose own paper has it
  /// moves without a stroke near it. On the labelled real set the water's paper
  /// measured 0.38-0.69 on the painted lakes (Lan Ying, Wang Ximeng; rectangles
  /// from -20 to +40 px round the labels) and 0.03-0.14 on the blank ones (Lan
  /// Ying's river, Xie Shichen's mist, Zhao Mengfu's river), where the false
  /// water strokes had switched the texture on. 1 = off (min_strokes decides).
  double net_structure = 0.25;
  double net_sigma = 2;  ///< pixels
  double net_piece = 0.1;
  /// The texture moves only where the water's bare paper round the pixel
  /// shows the net: net_structure's measure averaged over the paper with a
  /// Gaussian of net_local_sigma pixels at least net_local_min. The water
  /// estimate joins a misty sky or a far shore's bare paper to the lake (one
  /// piece, kept whole by support_reach), and there the texture drifted the
  /// faint distant hills; their paper measures 0.1-0.3 at 60 px, a painted
  /// lake's 0.4-0.9. On Lan Ying's lake with a rectangle reaching 140 px up
  /// into the sky, the sky's pixels changing by over 3 grey within 3 s went
  /// from 54 % to 2 % (the lake's 55 % either way); at the labels both lakes'
  /// figures are unchanged, and with the rectangle 60 and 80 px larger Lan
  /// Ying's moving ink off the water went 16.8 % to 13.6 % and 17.0 % to
  /// 13.7 %. Wang Ximeng's net is patchier: at 24 px and 0.3 it lost 6 points
  /// of its water moving, at 60 px and 0.25 none (scanned at 2 times 1.3).
  /// 0 = off.
  double net_local_sigma = 60;
  double net_local_min = 0.25;
  /// The water of one painting is one silk under one tone: a piece of the
  /// texture's domain (a connected part) whose mean colour lies farther than
  /// this from the largest piece's, in CIELAB a*b* (delta E, the lightness
  /// left out: ripples darken the water), lies under a wash of another colour
  /// (the ochre of a flat, a hill's tint) and stays still. Wang Ximeng's lake
  /// seen further right (wangximeng_marsh): a flat beyond its blue rocks, 6.0
  /// from the lake, moved 742 units of ink off the water; the pieces of the
  /// lakes of the other labels lie within 3.2 of their largest but for two on
  /// Lan Ying's lake, 4.8 (9 units off the water, 13 on) and 5.7 (34 off,
  /// none on). 0 = off.
  double max_piece_tint = 5.0;
  /// On water the texture moves, the still strokes refused by their shape
  /// alone (is_shape_mark: a net's arc, short, not elongated, curled) whose skeletons lie
  /// mostly in the water (extraction.water.min_in_water) are a net's arcs and
  /// dashes, the texture's own ink, not still marks (no still_margin round
  /// them either), where such marks cover at least mark_density of the square
  /// of half-side mark_reach round them (the mean along the skeleton): a net
  /// is many marks, a boat a few. A crisp fish-scale net's arcs touch and
  /// trace arc by arc (SkeletalStroke::net_arc); on Wang Ximeng's lake the
  /// marks near its boats and spits cover 0.01-0.11. Without it none of a
  /// synthetic crisp net's ink changes by over 10 grey in 1 s, with it 93 %
  /// (CrispNet.AFishScaleNetMovesAsATexture).
  bool take_marks = true;
  double mark_reach = 40;  ///< pixels
  double mark_density = 0.25;
  /// On water the texture moves, the water strokes the timeline leaves still
  /// (no room to stream along their track: a ripple line as long as the
  /// rectangle) whose skeletons lie mostly in the water move with the
  /// texture; off, they and a still_margin round them stay as painted.
  bool take_held = true;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v.choice(
        "mode", mode, {"auto", "on", "off"},
        {"", {}, "auto: when enough water strokes move and cover too little of the water's ink"});
    v("auto_below", auto_below,
      {"", Range::between(0, 1),
       "auto: on when moving strokes cover less than this of the water's ink"});
    v("min_strokes", min_strokes,
      {"", Range::at_least(0),
       "auto, with net_structure 1 (off): on when at least this many water strokes move"});
    v("period", period, {"frames", Range::between(20, 10000), "one phase's cycle"});
    v("edge", edge,
      {"px", Range::between(1, 500), "the motion fades in over this from the water's edge"});
    v("tone_sigma", tone_sigma,
      {"px", Range::between(1, 200), "Gaussian of the paper tone under the texture"});
    v("contrast_sigma", contrast_sigma,
      {"px", Range::between(1, 200), "Gaussian of the local mean the contrast is kept about"});
    v("min_structure", min_structure,
      {"", Range::between(-1, 1),
       "moves only where the structure runs along the flow above this (-1 = off)"});
    v("structure_sigma", structure_sigma,
      {"px", Range::between(1, 200), "Gaussian of that measure"});
    v("shore_margin", shore_margin,
      {"px", Range::between(0, 200),
       "the texture stays still within this of the land (the estimated water's edge)"});
    v("shore_share", shore_share,
      {"", Range::between(0, 1),
       "but at most this fraction of the water's local half-width (narrow water moves in its "
       "middle)"});
    v("island_margin", island_margin,
      {"px", Range::between(0, 200),
       "a piece of land standing in the water, smaller than a disc of shore_margin, keeps a "
       "still ring this wide"});
    v("still_margin", still_margin,
      {"px", Range::between(0, 200),
       "the texture stays still within this of a still stroke lying in the water"});
    v("support_reach", support_reach,
      {"px", Range::at_least(0),
       "the texture moves only in water within this of a moving water stroke (0 = off)"});
    v("region_margin", region_margin,
      {"px", Range::between(0, 200),
       "the texture stays still within this of the flow region's edge"});
    v("net_structure", net_structure,
      {"", Range::between(0, 1),
       "auto: on only where the water's bare paper's structure along the flow averages at "
       "least this (a ripple net; 1 = off: min_strokes decides)"});
    v("net_sigma", net_sigma,
      {"px", Range::between(0.5, 50), "Gaussian of that structure measure"});
    v("net_margin", net_margin,
      {"px", Range::between(0, 200),
       "the paper within this of the land is left out of the net test"});
    v("net_local_sigma", net_local_sigma,
      {"px", Range::between(0, 1000),
       "the texture moves only where the paper's net structure, averaged with a Gaussian of "
       "this, is at least net_local_min (0 = off)"});
    v("net_local_min", net_local_min, {"", Range::between(-1, 1), "see net_local_sigma"});
    v("take_marks", take_marks,
      {"",
       {},
       "the texture moves the still strokes refused by shape alone (short, not elongated, "
       "curled: a net's marks) lying mostly in the water"});
    v("take_held", take_held,
      {"",
       {},
       "the texture moves the water strokes left still (no room to stream) lying mostly in the "
       "water"});
    v("mark_reach", mark_reach,
      {"px", Range::between(1, 500),
       "take_marks: the marks' cover is taken over a square of this half-side round them"});
    v("mark_density", mark_density,
      {"", Range::between(0, 1),
       "take_marks: only marks that marks cover this much of the square round them (a net)"});
    v("max_piece_tint", max_piece_tint,
      {"", Range::between(0, 200),
       "a piece of the texture's domain whose mean colour lies farther than this (CIELAB a*b* "
       "delta E) from the largest piece's stays still: another wash (0 = off)"});
    v("net_piece", net_piece,
      {"", Range::between(0, 1),
       "a piece of water of at least this fraction of the texture's domain whose paper shows "
       "the net moves without a stroke near it (1 = never)"});
  }
};

/// How much the painting's structure runs along the flow: (J_nn - J_tt) /
/// (J_nn + J_tt) of the structure tensor J of its grey (gradients after a
/// 1 px Gaussian, J smoothed over 4 px, then the ratio over sigma pixels),
/// t the direction lines are drawn along (the flow, or across it when
/// perpendicular) and n its normal: 1 for lines along t, -1 across, 0 for
/// isotropic grain. CV_32F of the painting's size (CV_8UC3 BGR).
cv::Mat along_flow_structure(const cv::Mat& painting, const Vec2& direction, bool perpendicular,
                             double sigma);

/// Evidence of a ripple net too faint to split into strokes (issue 11 item
/// 2; TextureFlowOptions::net_structure): along_flow_structure over the
/// water's bare paper.
struct NetStructure {
  /// CV_32F, the painting's size: along_flow_structure at sigma within its
  /// blurs' reach of the paper (there the whole painting's to the bit), 0 farther out.
  cv::Mat structure;
  cv::Mat paper;    ///< CV_8UC1: the water less ink (grown 2 px) and less margin round the land
  double mean = 0;  ///< structure's mean over paper (0 when paper is empty)
};

/// painting: CV_8UC3 BGR; water, ink: CV_8UC1 of its size, 255 = water / ink;
/// direction: the flow (x right, y down); perpendicular: lines are drawn
/// across it; sigma, margin: pixels.
NetStructure net_structure(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                           const Vec2& direction, bool perpendicular, double sigma, double margin);

/// net's structure averaged over its paper only (a Gaussian of sigma px of
/// structure x paper over one of paper): how much the bare paper round each
/// pixel shows a net along the flow. CV_32F of the painting's size; 0 where no
/// paper lies within reach.
cv::Mat local_net_structure(const NetStructure& net, double sigma);

/// Where the texture may move, away from the shore (issue 11: the shore's
/// fringe ink and a bank's strata drawn along the flow stay still): water
/// pixels farther than min(margin, share x h) from the land, margin =
/// options.shore_margin, share = options.shore_share and h the water's local
/// half-width (the largest distance to the land in a square of half-side
/// 2 x margin round the pixel); island_margin round an island (a piece of land of less than
/// pi x margin^2 pixels not touching the frame's edge). In a lake that is the
/// margin; a river 2h wide keeps its middle.
/// water: CV_8UC1, 255 = water (everything else is land; the frame's edge
/// is not: the water runs on past it). Returns CV_8UC1 of its size, 255 = off the shore (all 255
/// when the margin is 0).
cv::Mat off_the_shore(const cv::Mat& water, const TextureFlowOptions& options);

/// The pieces of domain (8-connected parts) whose mean colour lies within
/// max_tint of the largest piece's, in CIELAB a*b* (CIE76 delta E with the
/// lightness left out; OpenCV's 8-bit Lab rescaled to a*, b* units): the
/// water's one tone (TextureFlowOptions::max_piece_tint). painting: CV_8UC3
/// BGR; domain: CV_8UC1 of its size, 255 = in. Returns CV_8UC1 of its size,
/// 255 = kept (domain itself when it has one piece or none).
cv::Mat pieces_of_one_tint(const cv::Mat& painting, const cv::Mat& domain, double max_tint);

class TextureFlow {
 public:
  /// painting: CV_8UC3 BGR; domain: CV_8UC1 of its size, 255 where the
  /// texture moves (the water without still strokes, obstacles and the
  /// moving strokes' places); field: px/frame over painting pixels;
  /// loop_frames > 0 makes the period divide the loop.
  TextureFlow(const cv::Mat& painting, const cv::Mat& domain, const FlowGrid& field,
              int loop_frames, const TextureFlowOptions& options = {});
  /// The box holding the domain (painting pixels); empty when there is none.
  const cv::Rect& box() const { return box_; }
  /// Writes the domain's pixels at frame into image (CV_8UC3, the painting's
  /// size); other pixels are left as they are.
  void apply(double frame, cv::Mat& image) const;
  double period() const { return period_; }
  /// CV_8UC1 of the painting's size, 255 where the texture travels at least
  /// 1 px over a period (the domain less its still edge).
  cv::Mat moving_mask(cv::Size painting_size) const;

 private:
  cv::Rect box_;
  cv::Mat domain_;    ///< CV_8UC1, box-sized
  cv::Mat tone_;      ///< CV_32FC3, box-sized paper tone
  cv::Mat ratio_;     ///< CV_32FC3, box-sized painting / tone (1 outside the domain)
  cv::Mat mean_;      ///< CV_32FC3, local mean of ratio
  cv::Mat velocity_;  ///< CV_32FC2, box-sized, px/frame, faded at the edge
  double period_ = 150;
};

}  // namespace inkflow
