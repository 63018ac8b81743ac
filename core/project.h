// The inkflow project file (issue 4): one hand-editable JSON document naming
// the painting, its flow regions, obstacles, global direction, stroke/flow
// relation, moving objects, scribbles and every parameter of every stage.
// Paths inside it are relative to the project file's folder.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/animation/animation_options.h"
#include "core/brush_mask.h"
#include "core/field/build_field.h"
#include "core/geometry.h"
#include "core/options_schema.h"

namespace inkflow {

/// A moving object (a boat): its centre follows path (painting pixels) from
/// start to start + duration seconds, pushing the water (Sec. 5.1).
struct ProjectObject {
  std::string name = "boat";
  Polyline path;
  double start = 0.0;      ///< seconds
  double duration = 10.0;  ///< seconds to travel the whole path
  double radius = 20.0;    ///< painting pixels
  bool loop = true;        ///< start again at the beginning of the path
};

/// A height scribble: a polyline on an object whose points stand height
/// painting pixels out of the object's plane (Sec. 4.1).
struct HeightScribble {
  Polyline path;       ///< painting pixels
  double height = 20;  ///< painting pixels
};

/// An object of the 2.5D scene (Sec. 4.1): an outline given as a polygon, or
/// a few points round it that Intelligent Scissors join along the painting's
/// edges; its depth in front of the background; its height scribbles.
struct SceneObjectSpec {
  std::string name = "object";
  Polyline polygon;    ///< the outline, painting pixels (or empty)
  Polyline scribble;   ///< points round the object (or empty), painting pixels
  double depth = 100;  ///< painting pixels in front of the background
  std::vector<HeightScribble> heights;
};

struct Project {
  static constexpr int kVersion = 1;
  std::string file;      ///< where it was read from / will be written (for relative paths)
  std::string painting;  ///< as written in the file (relative to the file's folder)
  std::vector<Rect> regions;
  std::vector<Polyline> polygons;
  /// The water, drawn by the user (painting pixels): overrides the water
  /// that identification estimates inside the regions. Empty = estimate it.
  std::vector<Polyline> water_polygons;
  /// The water corrected by hand (issue 17): brush strokes painted over the
  /// estimated (or drawn) water, in order; erasing strokes take water away.
  std::vector<MaskStroke> water_brush;
  std::string obstacle_mask;                ///< "" = none (relative path)
  std::vector<Polyline> obstacle_polygons;  ///< painting pixels
  std::vector<MaskStroke> obstacle_brush;   ///< painted (and erased) after the mask and polygons
  /// Where the water is frozen (its velocity 0; issue 17): polygons, then
  /// brush strokes painted and erased in order.
  std::vector<Polyline> freeze_polygons;
  std::vector<MaskStroke> freeze_brush;
  bool extracted_obstacles = true;  ///< also use the ink masses extraction finds
  std::vector<ProjectObject> objects;
  std::vector<Scribble> scribbles;
  /// Whirls and radiant centres placed by hand (Sec. 5.2), painting pixels.
  std::vector<CirculatingRegion> whirls;
  std::string strokes;                         ///< cached strokes.json ("" = extract at run time)
  std::vector<SceneObjectSpec> scene_objects;  ///< the 2.5D scene's objects
  double water_depth = 0;                      ///< the flow plane's depth, painting pixels
  /// The 2.5D scene's options ("scene.options": SceneOptions, checked when
  /// read by the caller's ProjectChecks::scene_options; walkthrough's type).
  nlohmann::json scene_options = nlohmann::json::object();
  /// Stage parameters. extraction is checked when read by the caller's
  /// SectionCheck (ExtractOptions; core does not know it); field is
  /// FieldOptions (its direction and relation are the project's global
  /// direction and relation); animation is AnimationOptions.
  nlohmann::json extraction = nlohmann::json::object();
  FieldOptions field;
  AnimationOptions animation;
  /// How `inkflow transfer` made this project ("transfer": its source, the
  /// groups, each placement and every option), kept so the run can be
  /// repeated; read back as written, not used by the stages. Empty = none.
  nlohmann::json transfer = nlohmann::json::object();

  /// A path from the file resolved against the project file's folder.
  std::string resolve(const std::string& relative) const;
  nlohmann::json to_json() const;
};

/// The freeze mask of a project: its polygons and brush strokes, CV_8UC1 of
/// size (255 = frozen); empty when it has none.
cv::Mat project_freeze_mask(const Project& project, cv::Size size);

/// The project's hand-made field edits (scribbles, whirls, freeze mask over
/// a painting of size) as build_field takes them.
FieldEdits project_field_edits(const Project& project, cv::Size size);

/// Checks a section of a project file that core cannot read itself (the
/// extraction options); throws InputError at source for a bad value.
using SectionCheck =
    std::function<void(const nlohmann::json& section, const OptionsSource& source)>;

/// The checks of the sections core cannot read itself (each may be empty).
struct ProjectChecks {
  SectionCheck extraction;     ///< "extraction": ExtractOptions
  SectionCheck scene_options;  ///< "scene.options": SceneOptions
};

/// Reads a project file. Unknown keys, wrong types and bad values throw
/// InputError naming the file, the line and the key; checks (when given)
/// check the sections core cannot read.
Project read_project(const std::string& path, const ProjectChecks& checks = {});

/// Writes a project file atomically.
void write_project(const std::string& path, const Project& project);

}  // namespace inkflow
