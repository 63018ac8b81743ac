// The animation pipeline of `inkflow animate` (issue 4), shared with the
// viewer, the tests and the bench: a project file in, everything the frames
// need out (strokes, obstacles, field, stroke pattern groups, timeline,
// texture-true background), GL-free. The frames are drawn by FrameRenderer
// (app/pipeline/frame_renderer.h).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/animation/boat_wake.h"
#include "core/animation/pattern_groups.h"
#include "core/animation/stroke_mesh.h"
#include "core/animation/stroke_timeline.h"
#include "core/animation/texture_flow.h"
#include "core/field/build_field.h"
#include "core/progress.h"
#include "core/project.h"
#include "core/stroke.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/water_strokes.h"
#include "walkthrough/scene_builder.h"

namespace inkflow::pipeline {

/// Reads a project file as every command does: read_project with its
/// extraction section checked against ExtractOptions' schema. Throws
/// InputError naming the file, the line and the key.
Project read_project_file(const std::string& path);

/// The project's 2.5D scene options ("scene.options", defaults for keys it
/// leaves out); InputError naming the project for a bad value.
SceneOptions project_scene_options(const Project& project, const std::string& project_path);

/// A boat of the project (its "objects" entry) and the scene object of the
/// same name that shows it (when there is one).
struct BoatSprite {
  std::string name;
  int scene_object = -1;  ///< index into the project's scene objects, -1 = none (it only pushes)
  cv::Mat texture;        ///< CV_8UC4 BGRA: the painting inside its outline (box-sized)
  cv::Rect box;           ///< where the painting shows it, painting pixels
};

/// The project's moving objects ("objects") as boats: seconds turned into
/// frames by fps; a boat whose name is a scene object's has that object's
/// outline (polygon or scissors) as its sprite and its centroid as its
/// painted centre (else its path's first point). cover: CV_8UC1, 255 inside
/// the sprites' outlines. Throws InputError naming the object.
struct ProjectBoats {
  std::vector<Boat> boats;
  std::vector<BoatSprite> sprites;
  cv::Mat cover;
};
ProjectBoats project_boats(const Project& project, const std::string& project_path,
                           const cv::Mat& painting, double fps);

/// The project's strokes (cached, or extracted now) with their water flags,
/// and its water: the project's water polygons when it draws them, else the
/// water estimated inside the regions (estimate_water_mask). ink: the ink
/// mask round the regions. Throws InputError naming the project.
struct StrokeWater {
  StrokeSet strokes;
  cv::Mat water;  ///< CV_8UC1 painting-sized, 255 = water
  cv::Mat ink;    ///< CV_8UC1 painting-sized, 255 = ink
  int water_strokes = 0;
  /// The direction water was identified along (unit): the project's, or the
  /// painted lines' where they differ (extraction.water.min_direction_correction).
  Vec2 water_direction;
  /// The orientation most painted lines run along (WaterIdentification::lines).
  Vec2 lines;
  /// Whether the identification told the water painted, not left blank
  /// (WaterIdentification::painted: its ink, net and strata tests).
  bool painted = false;
  /// Whether it did so by the net read along its strokes alone, the whole
  /// water's mean being under net_structure (a wide sky joined to the lake:
  /// extraction.water.net_near_min).
  bool painted_near_strokes = false;
  /// The water's segmented ink over its pixels (WaterIdentification::ink_fraction).
  double ink_fraction = 0;
  /// Why the strokes that are not water stay still
  /// (WaterStrokeFeatures::reason) and how many give each reason, most first;
  /// empty when the strokes come from a cached file (its flags stand).
  std::vector<std::pair<std::string, int>> still_reasons;
};
StrokeWater strokes_and_water(const Project& project, const std::string& project_path,
                              const cv::Mat& painting, const FlowRegions& regions,
                              const ExtractOptions& options, ProgressSink& progress);

/// Whether the water holds ink enough to be painted: its ink covers more than
/// 2 % of it. water, ink: CV_8UC1 of one size, 255 = water / ink.
bool water_is_inked(const cv::Mat& water, const cv::Mat& ink);

/// Whether the water is painted for the texture's "auto" mode (issue 11 item
/// 2): its ink covers at least 2 % of it and, unless net_structure is off,
/// its bare paper shows a ripple net (TextureFlowOptions::net_structure).
/// painting: CV_8UC3 BGR; water, ink: CV_8UC1 of its size, 255 = water /
/// ink (the water already cut to the regions, less obstacles); direction:
/// the flow (x right, y down); perpendicular: lines are drawn across it;
/// net: out, the measure (left empty when net_structure is off).
bool water_is_painted(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                      const Vec2& direction, bool perpendicular, const TextureFlowOptions& options,
                      NetStructure* net = nullptr);

/// What the commands say when a region holds no water strokes: kBlankWater,
/// or, where the texture moves on its own (water_is_painted with net on),
/// kNetWater.
const char* no_water_strokes_note(bool painted);

/// The line init and extract print when no water stroke was found: lines_note
/// (input_checks.h) when most painted lines run away from the direction water
/// was told along, else no_water_strokes_note of water_is_painted. painting,
/// water, ink: as water_is_painted; given, used: the flow typed and the one
/// water was told along (x right, y down); lines: WaterIdentification::lines;
/// texture: its options with lengths scaled to the scan; min_deg:
/// extraction.water.min_direction_correction; identified_painted:
/// WaterIdentification::painted (false: the water is blank whatever the net).
std::string no_water_strokes_line(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                                  const Vec2& given, const Vec2& used, const Vec2& lines,
                                  bool perpendicular, const TextureFlowOptions& texture,
                                  double min_deg, bool identified_painted);

/// Why the strokes that are not water stay still (WaterStrokeFeatures::reason)
/// and how many give each reason, most first.
std::vector<std::pair<std::string, int>> still_reasons(const WaterIdentification& id);

/// The line init and extract print on why the other strokes stay still: "still: 40 off
/// the water, 12 short, ..." (StrokeWater::still_reasons, at most `most`
/// reasons, the rest counted as "other"); "" when there are none.
std::string still_reasons_line(const std::vector<std::pair<std::string, int>>& reasons,
                               std::size_t most = 5);

/// Everything the frames of one project need.
struct AnimationScene {
  cv::Mat painting;    ///< CV_8UC3
  cv::Mat background;  ///< the painting with the animated strokes inpainted
  cv::Mat obstacles;   ///< CV_8UC1, 255 = obstacle
  /// CV_8UC1, 255 where no moving ink is drawn: obstacles and still ink
  /// (strokes that stay, ink no moving stroke covers), shown as painted.
  cv::Mat keep_out;
  /// CV_8UC1, how many moving strokes' render meshes cover each pixel in
  /// their painted places (mesh_coverage): each carries 1/count of its darkening.
  cv::Mat ink_share;
  cv::Mat hole;  ///< CV_8UC1, 255 where the background was filled (texture_fill)
  /// CV_8UC1, 255 where the painting's ink moves: the moving strokes' places
  /// and the water whose texture moves.
  cv::Mat moving;
  /// The water's texture carried along the field (null when off): it
  /// rewrites the background inside its box every frame.
  std::unique_ptr<TextureFlow> texture;
  cv::Mat region;                     ///< CV_8UC1, 255 = inside the flow regions
  StrokeSet strokes;                  ///< the water's strokes (the ones that may move)
  std::vector<SkeletalStroke> still;  ///< the region's other strokes, left as painted
  cv::Mat water;                      ///< CV_8UC1, 255 = water (estimated or drawn)
  cv::Mat ink;                        ///< CV_8UC1, 255 = ink round the regions
  FieldResult field;
  PatternGroups groups;
  AnimationOptions options;                  ///< in force (the project's, with the overrides)
  std::unique_ptr<StrokeTimeline> timeline;  ///< refers to strokes.strokes
  std::vector<StrokeFlesh> ribbons;          ///< render mesh per stroke (ribbon_flesh)
  std::vector<BoatSprite> boats;             ///< the moving objects, in the project's order
  std::unique_ptr<BoatWake> wake;            ///< their wake (null without boats)
  /// Meshes to draw at a frame: the moving strokes' instances (moved by the
  /// boats' wake); still strokes are part of the background. With boats this runs the wake to the
  /// frame: frames are cheapest in increasing order (not thread-safe).
  std::vector<StrokeMesh> meshes(double frame) const;
  /// The boats at a frame (in boats' order).
  std::vector<BoatPose> boat_poses(double frame) const;
  /// Strokes that move (and were inpainted away).
  std::size_t animated_count() const;
  /// The options in force, as the project's "animation" section.
  nlohmann::json options_json() const;
};

/// Builds the scene from a project file (already read). loop_frames (> 0:
/// the animation repeats after that many frames; 0: no loop) and seed, when
/// given, override the project's animation.timeline values. project_path
/// names the file in messages. fps (frames per second) turns the moving
/// objects' seconds into frames. The moving objects' outlines (the scene
/// objects of their names) are no obstacles, their strokes are dropped and
/// their place is inpainted: the water flows there once they have left.
/// Throws InputError for bad input.
std::unique_ptr<AnimationScene> prepare_animation(const Project& project,
                                                  const std::string& project_path,
                                                  std::optional<int> loop_frames,
                                                  std::optional<std::uint64_t> seed,
                                                  ProgressSink& progress, double fps = 30);

/// Draws the boats' sprites at their poses over a frame of the painting
/// (img: CV_8UC3, any size; the painting is scaled to it).
void composite_boats(const AnimationScene& scene, double frame, cv::Mat& img);

}  // namespace inkflow::pipeline
