// Telling the strokes that depict water from the other ink of a flow region
// (TVCG 2016 Sec. 4.2; after Xu et al. 2006, who decompose a painting into
// brush strokes and classify them). A water stroke is a long, thin, gently
// curved line lying in the water (estimate_water_mask), drawn along the flow
// or along its neighbours, and one of a family of similar near-parallel
// strokes (ripple lines, fish-scale and net waves, wash bands); isolated
// lines (sandbars, shore outlines), strokes across the flow (reeds, poles,
// figures), curled outlines (rocks, boats, houses) and short marks in
// clutter (foliage dots, pine needles, cun) stay still.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/stroke.h"
#include "stroke_extraction/water_mask.h"

namespace inkflow {

struct WaterStrokeOptions {
  WaterMaskOptions mask;
  double min_length = 14.0;        ///< shorter strokes are marks, not water, pixels
  double min_aspect = 4.0;         ///< length / mean width at least this
  double min_straightness = 0.55;  ///< chord / arc length at least this (an arc of 130 deg passes)
  double min_in_water = 0.5;       ///< fraction of the skeleton lying in the water
  double aligned_deg = 30.0;       ///< "along the flow": principal axis within this of the flow
  /// Neighbours count as a family within this distance (and this many mean
  /// widths, whichever is larger), pixels. A neighbour lies beside the
  /// stroke: its offset across the stroke's tangent is at least the two half
  /// widths, so the pieces of one broken line (a boat's or a roof's, end to
  /// end) are no family of each other. The pieces of one trace that
  /// extraction cut where a second stroke begins (extraction.split; they
  /// share the cut point) are one line: their family is the share of all
  /// their samples that neighbours back, and the family counts below count
  /// them once. A family is strokes that are water together: a stroke backed
  /// only by strokes that fail a rule themselves is "isolated (its family is
  /// not water)".
  double family_distance = 40.0;
  double family_widths = 3.0;
  double family_deg = 25.0;  ///< neighbours' tangents within this of the stroke's
  double min_family = 0.25;  ///< fraction of the stroke with a near-parallel neighbour
  /// Strokes not along the global flow (whirl arcs, ripple rings) must be
  /// backed by their family over at least this fraction of their length.
  double min_family_unaligned = 0.5;
  double max_clutter = 0.06;  ///< mean rough ink round the stroke at most this
  /// Water is looked for on both sides of a stroke up to this far beyond its
  /// flesh, pixels; outside the flow region counts as land.
  double side_distance = 14.0;
  /// Objects standing in the water (stakes, posts, trees, figures) are land:
  /// ink blobs of at least object_min_area px whose extent across the flow
  /// is at least object_across times their extent along it, grown by
  /// object_margin px.
  double object_min_area = 40;
  double object_across = 0.5;
  double object_margin = 5;
  double min_sides = 0.6;  ///< fraction of those looks that find water, on the poorer side
  /// Strokes at least this wide (mean, pixels) are broad wash bands: for
  /// them a side that runs along an ink mass for at least half its length
  /// counts as water (a band laid along a rock's foot, peeled off it by
  /// find_ink_masses). 0 = never.
  double wash_width = 14.0;
  /// Strokes at least this wide (mean, pixels) need water on one side only:
  /// a band this broad is a piece of the water's surface, wider than the
  /// side test looks (twice side_distance), never a shore's outline. The
  /// lake's last band before its bank has the bank on one side. Lan Ying's
  /// lake scanned with a darker gamma (255 x^1.3): its 42-px band read as a
  /// shore, and the painted water moving fell from 69 % to 33 % (61 % now).
  /// Narrower bands (a marsh's 16-px strata turned on its side) keep the
  /// two-sided test. 0 = never.
  double broad_band_width = 28.0;
  /// A whirl's rings are water only when its eye (a disc of 0.7 times the
  /// innermost ring's radius round the centre) is paper: at most this
  /// fraction of it inked, the rings' own ink aside. The curled outline of a
  /// rock's end has the rock inside. 1 = no check.
  double max_eye_ink = 0.15;
  /// A line whose two sides' paper (ink-free pixels up to side_distance px
  /// beyond its flesh) differ by more than this CIE76 delta E is a boundary
  /// (the outline of a spit, sandbar or bank: sand, mineral green or a wash
  /// on one side, water on the other), not a ripple. 0 = off.
  double max_side_contrast = 9.0;
  /// Water left blank (liubai) takes no families from the land: where the water holds under 2 % ink
  /// or its bare paper shows no ripple net (the mean along-flow structure of the water less its ink
  /// and less net_margin round the land, at net_sigma, below net_structure: as animation.texture
  /// tells painted water), a water stroke's family (the water strokes linked to it by backing,
  /// itself included) that reaches the land (a point of one of its skeletons within blank_reach px
  /// of the region's ground that is not water; the region's edge is no land) stays still unless it
  /// holds at least blank_min_family strokes (so many lines are a painted lake the net test
  /// missed); a whirl (its rings are one family), reaching the land or not, stays still unless it
  /// has at least blank_min_rings rings. A marsh's sandbar and bank lines beside a blank river run
  /// on into the land, in twos and threes or, with a generous rectangle over the banks, a dozen;
  /// painted ripples on blank water lie out in it. On the labelled real set turned and mirrored,
  /// Zhao Mengfu's blank marsh moved 169-998 units in four of five orientations and the bridge's
  /// blank water one 146-unit arc turned 90 degrees; with the rectangle 60 and 80 px larger the
  /// marsh's banks above moved 1082 and 2436 units (families of 9 and 13, when 5 strokes sufficed),
  /// and the bridge's scanned at 1.25 times a shore's two arcs taken for a whirl 1094; 0 in all
  /// with these. 0 = off.
  int blank_min_family = 50;
  int blank_min_rings = 3;
  double blank_reach = 2.0;  ///< pixels
  /// Water whose lines are mostly refused is left blank too: where the
  /// segmented ink covers more than strata_ink of the water and the strokes
  /// told water so far carry under strata_cover of the lines' ink (length x
  /// mean width x in_water, over the water strokes and the lines that pass
  /// min_length, min_aspect and min_straightness but fail a later test:
  /// isolated, a shore, a boundary, across the flow, in clutter, off the
  /// water), the ink is a marsh's banks and reeds drawn as strata along the
  /// flow, whose bare paper shows the structure of a net. A net's short marks
  /// and arcs count for neither, so a net of dashes stays painted. A painted
  /// lake's dense ink is its strokes (Lan Ying: 35 % ink, its water strokes
  /// carry 0.85 of the lines, 0.43 at least over the real set's variations),
  /// and a net too faint to split lies under the
  /// segmentation (Wang Ximeng: 2-4 % ink, its lines mostly refused shores).
  /// Zhao Mengfu's marsh flats: 24 % ink, 0.21 carried by three strata told
  /// water. 0 = off.
  double strata_ink = 0.1;
  double strata_cover = 0.3;
  /// Lines on a net too faint to split are a bank's strata: where the water
  /// is painted, its segmented ink covers at most strata_ink of it (the net
  /// lies under the segmentation) and the strokes told water so far carry
  /// under net_line_cover of the lines' ink (as strata_cover), those strokes
  /// stay still and the net moves as a texture (animation.texture). Wang
  /// Ximeng's lake seen further right (wangximeng_marsh): 7 % ink, 0.33 of
  /// the lines carried by the dark strata under its reed islets and flats,
  /// all 8 of its water strokes on land (0.06-0.41 over the real set's
  /// variations; 0.63 at 0.75 times); the fish-scale lake with 40-60 px more
  /// of its spits: 0.29-0.36. Lan Ying's lake, drawn in lines, has 34 % ink.
  /// 0 = off.
  double net_line_cover = 0.45;
  /// The net test reads the paper round the strokes too: a misty sky the
  /// estimate joins to the lake dilutes the whole water's mean (Lan Ying's
  /// lake cut from the sample scan with 100-140 px of sky in the rectangle:
  /// 0.18-0.24, so all its strokes stayed as if on blank water). The water is
  /// also painted where the net measure averaged with a Gaussian of
  /// net_local_sigma px over the bare paper, read along the strokes told water
  /// so far, is at least net_near_min: 0.62-0.83 on Lan Ying's lake over every
  /// variation of the real set (0.63 with the sky), at most 0.44 on the blank
  /// crops' false strokes (a bank line's own edges give its paper some
  /// structure; Zhao Mengfu's flats 0.57, told blank by strata_ink). 0 = the
  /// whole water's mean only.
  double net_local_sigma = 60;
  double net_near_min = 0.55;
  double net_structure = 0.25;
  double net_sigma = 2.0;    ///< pixels
  double net_margin = 12.0;  ///< pixels
  /// The direction a user types is rough. The painted lines that run within
  /// aligned_deg of it (at least min_length long, min_aspect elongated and
  /// min_straightness straight) give its orientation exactly: their
  /// length-weighted mean axis replaces the given one for every test here
  /// when the two differ by more than this many degrees. 90 = never.
  double min_direction_correction = 5.0;
  /// Only the water moves: a water stroke whose end runs out of the water
  /// (beyond its own half width and this margin, pixels) is cut where it
  /// leaves; the cut-off end stays still as a stroke of its own. Ends shorter
  /// than trim_min_length px are left on. trim_margin < 0 = no cutting.
  double trim_margin = 4.0;
  double trim_min_length = 10.0;
  /// A boat's lines are no ripples: a family of at most boat_max_family water
  /// strokes (those linked by backing, as for blank_min_family) one of whose
  /// skeletons comes within boat_reach px of an island stays still. An island
  /// is land inside the water: a piece of the region's ground that is not
  /// water, touches neither the region's edge nor an ink mass (a rock), is
  /// smaller than a disc of boat_island_radius px and stands across the flow
  /// (its extent across it at least object_across times its extent along it):
  /// a boat's cabin, its figures and their poles, which the rough-ink test
  /// takes out of the water. A hull drawn along the flow in two or three
  /// pieces backs itself as a family: on Wang Ximeng's lake its three pieces
  /// (234 units of ink, all of it off the water) were the only moving strokes.
  /// A painted lake's ripples form larger families, and ripples pass a rock
  /// (an ink mass) or run beside a wavy line the rough-ink test cut out (an
  /// island along the flow). 0 = off.
  int boat_max_family = 3;
  double boat_island_radius = 24.0;
  double boat_reach = 2.0;

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("mask", mask, {"", {}, "the water inside the regions (estimate_water_mask)"});
    v("min_length", min_length,
      {"px", Range::between(0, 10000), "shorter strokes are marks, not water"});
    v("min_aspect", min_aspect, {"", Range::between(0, 1000), "length / mean width at least this"});
    v("min_straightness", min_straightness,
      {"", Range::between(0, 1), "chord / arc length at least this (an arc of 130 deg passes)"});
    v("min_in_water", min_in_water,
      {"", Range::between(0, 1), "fraction of the skeleton lying in the water"});
    v("aligned_deg", aligned_deg,
      {"deg", Range::between(0, 90), "along the flow: principal axis within this of the flow"});
    v("family_distance", family_distance,
      {"px", Range::between(1, 1000),
       "neighbours count as a family within this distance (or family_widths mean widths, the "
       "larger)"});
    v("family_widths", family_widths, {"", Range::between(0, 100), "see family_distance"});
    v("family_deg", family_deg,
      {"deg", Range::between(0, 90), "neighbours' tangents within this of the stroke's"});
    v("min_family", min_family,
      {"", Range::between(0, 1), "fraction of the stroke with a near-parallel neighbour"});
    v("min_family_unaligned", min_family_unaligned,
      {"", Range::between(0, 1),
       "strokes not along the flow (whirl arcs, ripple rings) need their family over this "
       "fraction"});
    v("max_clutter", max_clutter,
      {"", Range::between(0, 1), "mean rough ink round the stroke at most this"});
    v("side_distance", side_distance,
      {"px", Range::between(1, 200),
       "water is looked for on both sides up to this far beyond the flesh"});
    v("object_min_area", object_min_area,
      {"px^2", Range::between(0, 1e9),
       "objects in the water (stakes, figures): ink blobs at least this large ..."});
    v("object_across", object_across,
      {"", Range::between(0, 100),
       "... whose extent across the flow is at least this times their extent along it ..."});
    v("object_margin", object_margin,
      {"px", Range::between(0, 100), "... grown by this, are land"});
    v("min_sides", min_sides,
      {"", Range::between(0, 1), "fraction of the side looks that find water, on the poorer side"});
    v("wash_width", wash_width,
      {"px", Range::at_least(0),
       "strokes this wide are wash bands: a side along an ink mass for half their length counts "
       "as water (0 = never)"});
    v("broad_band_width", broad_band_width,
      {"px", Range::at_least(0),
       "strokes this wide need water on one side only (a band of the water's surface, no "
       "outline; 0 = never)"});
    v("max_eye_ink", max_eye_ink,
      {"", Range::between(0, 1),
       "a whirl's rings are water only when at most this fraction of its eye is inked (1 = no "
       "check)"});
    v("trim_margin", trim_margin,
      {"px", Range::between(-1, 200),
       "a water stroke's end beyond its half width and this out of the water is cut off and "
       "stays still (< 0 = never)"});
    v("trim_min_length", trim_min_length,
      {"px", Range::at_least(0), "shorter ends out of the water are left on"});
    v("boat_max_family", boat_max_family,
      {"", Range::at_least(0),
       "a family of at most this many water strokes that reaches an island (a boat's cabin or "
       "figures) is a boat's lines and stays still (0 = off)"});
    v("boat_island_radius", boat_island_radius,
      {"px", Range::between(0, 1000),
       "islands: land inside the water smaller than a disc of this radius, standing across the "
       "flow, no ink mass"});
    v("boat_reach", boat_reach,
      {"px", Range::at_least(0),
       "a family reaches an island when a point of its skeletons lies "
       "this near it"});
    v("min_direction_correction", min_direction_correction,
      {"deg", Range::between(0, 90),
       "the painted lines' mean orientation replaces the given direction when they differ by "
       "more than this (90 = never)"});
    v("max_side_contrast", max_side_contrast,
      {"", Range::between(0, 200),
       "a line whose two sides' paper differ by more than this delta E is a boundary (spit, bank "
       "outline), not water (0 = off)"});
    v("blank_min_family", blank_min_family,
      {"", Range::at_least(0),
       "on water left blank (under 2 % ink, or its paper shows no ripple net) a water stroke's "
       "family that reaches the land stays still unless it holds this many strokes (0 = off)"});
    v("blank_min_rings", blank_min_rings,
      {"", Range::at_least(0),
       "on water left blank a whirl stays still unless it has this many rings (0 = off)"});
    v("blank_reach", blank_reach,
      {"px", Range::at_least(0),
       "a family reaches the land when a point of its skeletons lies this near it"});
    v("strata_ink", strata_ink,
      {"", Range::between(0, 1),
       "water whose ink covers more than this of it, with under strata_cover of its lines' ink "
       "water strokes (the rest refused lines), is left blank (a marsh's strata; 0 = off)"});
    v("net_local_sigma", net_local_sigma,
      {"px", Range::between(0, 1000),
       "the water is painted too where the net measure averaged with a Gaussian of this, read "
       "along the water strokes, reaches net_near_min (0 = the whole water's mean only)"});
    v("net_near_min", net_near_min, {"", Range::between(-1, 1), "see net_local_sigma"});
    v("strata_cover", strata_cover,
      {"", Range::between(0, 1), "see strata_ink: the water strokes' share of the lines' ink"});
    v("net_line_cover", net_line_cover,
      {"", Range::between(0, 1),
       "on painted water with at most strata_ink ink (a faint net), the water strokes stay still "
       "when they carry under this share of the lines' ink: a bank's strata; the net moves as a "
       "texture (0 = off)"});
    v("net_structure", net_structure,
      {"", Range::between(0, 1),
       "water whose bare paper's structure along the flow averages below this shows no ripple "
       "net"});
    v("net_sigma", net_sigma, {"px", Range::between(0.5, 50), "Gaussian of that measure"});
    v("net_margin", net_margin,
      {"px", Range::between(0, 200), "the bare paper keeps this far from the land"});
  }
};

/// What decided one stroke.
struct WaterStrokeFeatures {
  double length = 0, aspect = 0, straightness = 0, in_water = 0, alignment = 0;
  double family = 0;   ///< fraction of the stroke with a near-parallel neighbour
  double clutter = 0;  ///< mean rough ink round the stroke
  /// fraction of looks to its poorer side that find water (its better side: a broad band)
  double sides = 0;
  double side_contrast = 0;  ///< delta E between the paper on its two sides
  /// the water's net measure (net_local_sigma) along its skeleton; 0 where not measured
  double net_local = 0;
  bool water = false;
  std::string reason;  ///< why it is not water ("" when it is)
};

struct WaterIdentification {
  cv::Mat water;  ///< CV_8UC1 painting-sized, 255 = water
  cv::Mat ink;    ///< CV_8UC1 painting-sized, 255 = ink (segment_ink) round the region
  std::vector<WaterStrokeFeatures> features;  ///< one per stroke
  int water_strokes = 0;
  /// The flow direction the tests used (unit; the given one, or the painted
  /// lines' when they differ by more than min_direction_correction).
  Vec2 direction;
  /// The orientation most of the painted lines in the set run along (unit
  /// axis, x >= 0), whatever the direction given; zero when there are none,
  /// or when net arcs (SkeletalStroke::net_arc) are longer in all than the
  /// lines: a net's trunk or post is no hint for the direction.
  /// Lines more than aligned_deg from the direction given are not told water,
  /// so where no water stroke is found the commands name it.
  Vec2 lines;
  /// The water's bare paper's mean structure along the flow (net_structure)
  /// and whether the water is painted (at least 2 % ink and that measure at
  /// least WaterStrokeOptions::net_structure, and not strata: strata_ink)
  /// rather than left blank.
  double net = 0;
  bool painted = false;
  double ink_fraction = 0;  ///< the water's segmented ink / its pixels
  /// The net measure along the strokes told water before the blank rules
  /// (net_local_sigma; net when none are or it is off).
  double net_near_strokes = 0;
  /// The strokes told water before the blank rules: their share of the
  /// lines' ink (strata_ink; 1 when the water holds no lines).
  double stroke_cover = 1;
};

/// Whether a stroke is a mark by its shape alone, the identification's first
/// three tests: shorter than min_length, less elongated (length / mean width)
/// than min_aspect, or less straight (chord / arc length) than
/// min_straightness ("short", "not elongated", "curled"), or an arc traced in
/// a mesh of touching arcs (SkeletalStroke::net_arc). On water painted as
/// a net such marks are the net's arcs and dashes, which the texture moves
/// (animation.texture.take_marks). Lengths in painting pixels, as options'
/// (scaled by the extraction's scale when taken from ExtractOptions::effective).
bool is_shape_mark(const SkeletalStroke& stroke, const WaterStrokeOptions& options);

/// Identifies the water strokes of a set extracted from painting (CV_8UC3
/// BGR) inside region (CV_8UC1 painting-sized, 255 = flow region).
/// direction: global flow direction (x right, y down), corrected to the
/// painted lines' orientation (min_direction_correction); perpendicular: the
/// painter's strokes run across it. A water stroke's ends that run out of
/// the water are cut off (trim_margin) and appended to set as still strokes,
/// with features of their own. water_override: CV_8UC1 painting-sized
/// water mask given by the user (empty = estimate it). Sets every stroke's
/// `water` flag in set and returns the mask and each stroke's features.
/// The ink is measured as the extraction measured it, from set.params: its
/// density options (lengths times its scale), contrast gain and segmentation
/// thresholds as used; the defaults where the set records none.
WaterIdentification identify_water_strokes(const cv::Mat& painting, const cv::Mat& region,
                                           StrokeSet& set, const Vec2& direction,
                                           bool perpendicular,
                                           const WaterStrokeOptions& options = {},
                                           const cv::Mat& water_override = cv::Mat());

}  // namespace inkflow
