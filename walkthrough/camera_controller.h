// The walk-through viewer's camera and input (issue 5, Sec. 4.1's "walk
// through the scene"): a camera with a position, a yaw and a pitch that the
// mouse turns, orbits and zooms and the keys walk, and one edge detector for
// every key and button. GL-free, so the viewer's controls are tested without
// a display.
#pragma once

#include <vector>

#include "walkthrough/scene_renderer.h"

namespace inkflow {

/// The controls' sensitivities.
struct CameraControls {
  double look_per_pixel = 0.004;       ///< radians of yaw or pitch per pixel of drag
  double max_pitch = 1.5;              ///< |pitch| at most this, radians
  double fov_per_notch = 2.0;          ///< degrees of field of view per mouse-wheel notch
  double min_fov = 10, max_fov = 100;  ///< degrees
};

/// A walk-through camera in scene units (glTF axes: x right, y up, z towards
/// the viewer). Yaw 0 looks along -z; pitch > 0 looks up.
class CameraController {
 public:
  /// home: the camera reset() returns to; walk_speed: scene units a second.
  CameraController(const SceneCamera& home, double walk_speed, const CameraControls& controls = {});
  /// Back to the home camera: its position, looking at its target (the
  /// orbit distance is the distance to it), its field of view.
  void reset();
  /// A drag by (dx, dy) window pixels turns the view (dx right: turn right;
  /// dy down: look down).
  void look(double dx, double dy);
  /// A drag by (dx, dy) window pixels turns round the point ahead at the
  /// orbit distance, which stays where it is.
  void orbit(double dx, double dy);
  /// notches > 0 (wheel up) narrows the field of view (zooms in).
  void zoom(double notches);
  /// Walks seconds at the walk speed along (right, up, forward) weights:
  /// forward is the view direction, right is level, up is +y.
  void walk(double right, double up, double forward, double seconds);

  Vec3 position() const { return position_; }
  Vec3 forward() const;
  Vec3 target() const;  ///< the point ahead at the orbit distance
  double fov() const { return fov_; }
  /// The camera to draw with (home's near and far planes).
  SceneCamera camera() const;

 private:
  SceneCamera home_;
  double speed_;
  CameraControls c_;
  Vec3 position_{0, 0, 0};
  double yaw_ = 0, pitch_ = 0, fov_ = 45, orbit_distance_ = 1;
};

/// Presses from states: pressed(id, down) is true when id is down now and
/// was not at the previous call for id (one detector for every key and
/// button; ids are any non-negative integers, e.g. GLFW key codes).
class InputEdges {
 public:
  bool pressed(int id, bool down);

 private:
  std::vector<char> was_;
};

}  // namespace inkflow
