// Camera moves through a project's 2.5D scene (issue 13, "Tours"): presets
// in the manner of depth-image animators (a dolly towards the painting, an
// orbit round it, a pan along it), or the user's keyframes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "walkthrough/scene_renderer.h"

namespace inkflow::pipeline {

/// A preset move, or the user's keyframes.
enum class TourPath { kDolly, kOrbit, kPan, kKeys };

/// One keyframe: where the camera is at a time.
struct CameraKey {
  double time = 0;  ///< seconds from the tour's start
  SceneCamera camera;
};

/// A tour: the camera at every time of a clip of `seconds`.
struct CameraTour {
  TourPath path = TourPath::kDolly;
  double seconds = 10;
  /// Preset moves: the default camera (facing the painting) and how far
  /// they go: dolly, the fraction of the distance to the painting the camera
  /// comes closer; orbit, degrees to each side round the vertical axis
  /// through the target; pan, the fraction of the scene's width to each side.
  SceneCamera start;
  double amount = 0;
  double scene_width = 1;  ///< scene units (pan)
  /// kKeys: the keyframes, times increasing, the first at 0.
  std::vector<CameraKey> keys;

  /// The camera at time t (seconds; wrapped into [0, seconds)). Presets go
  /// there and back along a cosine ease, so the tour loops seamlessly;
  /// keyframes are joined by a Catmull-Rom spline through their positions
  /// and targets (the field of view linear), held after the last key.
  SceneCamera at(double t) const;
};

/// The preset's tour from the default camera (scene_width in scene units):
/// dolly 35% closer, orbit 20 degrees each side, pan 15% of the width each side.
CameraTour preset_tour(TourPath path, const SceneCamera& start, double scene_width, double seconds);

/// Keyframes from a JSON file: {"keys": [{"time": s, "camera": [px, py, pz,
/// tx, ty, tz], "fov": deg}, ...]} (camera in scene units as `shot
/// --camera`; fov optional, default 45). Times start at 0 and increase; a
/// key's position may not be its target. InputError naming the file, the key
/// and the line otherwise. The tour lasts `seconds` (0: the last key's time).
CameraTour read_tour_keys(const std::string& path, double seconds);

/// "dolly", "orbit" or "pan" -> the preset; std::nullopt for anything else
/// (a keyframes file).
std::optional<TourPath> tour_preset(const std::string& name);

}  // namespace inkflow::pipeline
