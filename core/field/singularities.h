// Singular points and flow patterns (TVCG 2016 Sec. 4.4): the Poincaré index
// on the grid finds singular points, which are classified as centres/foci,
// saddles and nodes; circulating regions F_circulate surround the centres (the
// rest is F_stream), and strokes whose flow paths are arcs around a centre are
// labelled circulating.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/field/flow_grid.h"
#include "core/stroke.h"

namespace inkflow {

enum class SingularityKind { kCentre, kFocus, kNode, kSaddle };
std::string to_string(SingularityKind k);

struct Singularity {
  Vec2 position;  ///< painting pixels
  SingularityKind kind = SingularityKind::kCentre;
  int index = 1;  ///< Poincaré index (+1 centre/focus/node, -1 saddle)
};

/// Poincaré index of the loop through the 2 x 2 cells with top-left (i, j):
/// the winding of the field's angle round the loop / 2 pi. For an axial
/// (orientation) field, pass axial = true and the (cos 2a, sin 2a) grid: the
/// winding of a, which may be a half-integer.
double poincare_index(const FlowGrid& field, int i, int j, bool axial = false);

struct SingularityOptions {
  double smoothing = 1.5;       ///< Gaussian sigma (cells) applied before the index
  double merge_distance = 3.0;  ///< detections closer than this (cells) are one point
  double ring_radius = 3.0;     ///< radius (cells) of the ring used to classify
  nlohmann::json to_json() const;
};

/// Finds and classifies the +-1 singular points of a field. axial: the field
/// is an orientation field (see InitialField::axial). Classification looks at
/// the angle between the field and the radial direction on a ring round the
/// point: tangential = centre, radial = node, in between = focus; index -1 =
/// saddle. Solid cells are skipped.
std::vector<Singularity> find_singularities(const FlowGrid& field, bool axial,
                                            const std::vector<unsigned char>& solid,
                                            const SingularityOptions& options = {});

/// A circulating region F_circulate: a disc round a centre.
struct CirculatingRegion {
  Vec2 centre;               ///< painting pixels
  double radius = 0;         ///< painting pixels
  int spin = 1;              ///< +1 clockwise on screen (y down), -1 counter-clockwise
  bool radiant = false;      ///< a node (ripples spreading from the centre) rather than a whirl
  std::vector<int> strokes;  ///< ids of the circulating strokes
};

struct CirculationOptions {
  double tangential_cos = 0.5;  ///< |cos(field, radial)| below this counts as tangential
  double ring_fraction = 0.6;   ///< rings with at least this fraction tangential grow the region
  double min_radius_cells = 3;  ///< smaller regions are discarded
  double max_radius_cells = 60;
  double stroke_inside = 0.6;  ///< fraction of a flow path inside the region to be circulating
  /// Whirls only where painted arcs support them (issue 11): a circulating
  /// stroke's flow path must itself turn at least this far round the centre,
  /// a region needs min_strokes of them and min_radius pixels.
  double min_turn_deg = 30.0;
  int min_strokes = 2;
  double min_radius = 20.0;
  nlohmann::json to_json() const;
};

/// Grows a circulating region round each centre of the axial field, labels the
/// circulating strokes (flow paths mostly inside it and running round it), and
/// chooses each whirl's spin so its side next to the main stream moves with the
/// stream (V_global): the stream side is the one away from the axis of the
/// nearest upstream obstacle (an eddy shed behind a rock), or, with none, the
/// side where the stream field is faster. obstacle_centres: painting pixels.
std::vector<CirculatingRegion> find_circulating_regions(
    const std::vector<Singularity>& singularities, const FlowGrid& axial, const FlowGrid& stream,
    const std::vector<SkeletalStroke>& strokes, const std::vector<Vec2>& obstacle_centres,
    const Vec2& direction, const CirculationOptions& options = {});

/// A stroke whose flow path is a circular arc round a centre (a Chiu-je stroke).
struct ArcStroke {
  int stroke = 0;       ///< stroke id
  Vec2 centre;          ///< fitted circle centre, painting pixels
  double radius = 0;    ///< pixels
  double span_deg = 0;  ///< angle the stroke covers round the centre
};

struct ArcOptions {
  double min_span_deg = 60.0;  ///< arcs must turn at least this far round their centre
  double max_residual = 0.12;  ///< RMS distance from the circle / radius
  double max_radius = 0.3;     ///< fraction of the region's smaller side
  double cluster = 0.6;        ///< arcs whose centres lie within cluster * radius join
  int min_arcs = 2;            ///< arcs a whirl needs (one arc of >= 150 degrees also does)
  double region_scale = 2.0;   ///< region radius = this * the largest arc radius
  nlohmann::json to_json() const;
};

/// The strokes whose skeletons are circular arcs (least-squares circle fit).
std::vector<ArcStroke> find_arc_strokes(const std::vector<SkeletalStroke>& strokes,
                                        const Rect& region, const ArcOptions& options = {});

/// Circulating regions from clusters of arc strokes round a common centre (the
/// painter's Chiu-je strokes round a whirl, Sec. 4.4), merged with the regions
/// already found (a region whose centre lies in another is dropped). Spin as
/// for find_circulating_regions.
/// A cluster whose centre lies on an obstacle (strokes bending round a rock)
/// or whose arcs cover less than a half turn in total is not a whirl.
/// solid: the stream grid's obstacle cells (may be empty).
std::vector<CirculatingRegion> regions_from_arcs(const std::vector<ArcStroke>& arcs,
                                                 std::vector<CirculatingRegion> existing,
                                                 const FlowGrid& stream,
                                                 const std::vector<unsigned char>& solid,
                                                 const std::vector<Vec2>& obstacle_centres,
                                                 const Vec2& direction,
                                                 const ArcOptions& options = {});

/// Cell mask (1 = inside some circulating region).
std::vector<unsigned char> circulating_mask(const FlowGrid& grid,
                                            const std::vector<CirculatingRegion>& regions);

}  // namespace inkflow
