// The walk-through viewer (issue 5): a GLFW window (OpenGL 3.3 core) showing
// the 2.5D scene with the water animated by the shared stroke renderer, a
// walk-through camera (W/A/S/D and Q/E to move, mouse drag to look, right
// drag to orbit, scroll for the field of view, R to reset), F11 or --kiosk
// for full screen, P for a screenshot, V to record a video of the view, and a
// HUD (Dear ImGui) with the frame rate, every key, and the camera as `inkflow
// shot` options. Esc closes it (not in kiosk mode, which loops forever).
// O starts a scribble: clicks put points round an object on the painting,
// Backspace takes the last back, Enter finishes it (on_scribble), Esc drops it.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/animation/stroke_mesh.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_renderer.h"

namespace inkflow {

/// An input event played into the viewer at a frame (tests, scripted tours):
/// a key press or a left click at a window position (pixels, top-left origin).
struct ViewerEvent {
  enum class Kind { kKey, kClick };
  int frame = 0;
  Kind kind = Kind::kKey;
  int key = 0;    ///< a GLFW key code (kKey)
  Vec2 position;  ///< window pixels (kClick)
};

/// What the viewer's scribble tool gives back when a scribble is finished.
struct ScribbleResult {
  std::string message;         ///< shown in the HUD (and on stderr)
  std::optional<Scene> scene;  ///< the scene to show from now on (empty: unchanged)
};

struct ViewerOptions {
  int width = 1280, height = 720;
  bool kiosk = false;  ///< full screen, no HUD, Esc ignored, loops forever
  /// No window: an offscreen EGL context of width x height (as `inkflow
  /// shot` uses), no display needed; input comes only from script, so set
  /// max_frames (tests, scripted tours, screenshots on servers).
  bool headless = false;
  double fps = 30;         ///< animation frames per second
  int loop_frames = 0;     ///< > 0: the animation's frame count wraps at this
  int max_frames = 0;      ///< > 0: close after this many frames drawn (tests)
  std::string screenshot;  ///< written when P is pressed, and when the viewer closes
  /// V starts and stops recording the view (without the HUD) to this video
  /// (format by extension; the animation advances one frame per drawn
  /// frame while it records, so the video plays at fps). "" = V is off.
  std::string recording;
  std::string title = "inkflow";    ///< window title
  std::vector<ViewerEvent> script;  ///< events played in at their frames
  /// Called when a scribble is finished (Enter with >= 3 points): the points
  /// clicked round an object, painting pixels on the background's plane.
  /// Empty: the scribble tool is off.
  std::function<ScribbleResult(const Polyline& points)> on_scribble;
};

/// What animates the water: the painting, its background and obstacles as
/// the StrokeRenderer wants them, the stroke meshes at a frame, and where the
/// scene's moving objects are at a frame (may be empty: at their places).
struct WaterSource {
  cv::Mat painting, background, obstacles;
  cv::Mat ink_share;  ///< optional CV_8UC1 coverage count (StrokeRenderer)
  std::function<std::vector<StrokeMesh>(double frame)> meshes;
  std::function<std::vector<ObjectPose>(double frame)> poses;
  /// Optional: writes the background with the water's moving texture at a
  /// frame into its CV_8UC3 argument (inside texture_box, painting pixels).
  std::function<void(double frame, cv::Mat& background)> texture;
  cv::Rect texture_box;
};

/// The frame rate a viewer reached, for reports.
struct ViewerStats {
  int frames = 0;
  double seconds = 0;
  double fps() const { return seconds > 0 ? frames / seconds : 0; }
};

/// Opens the window and runs until it is closed (or max_frames). water may be
/// null (the still painting on the water). Throws ProcessingError when no
/// window or GL 3.3 context can be made (no display: use `inkflow shot`, or
/// xvfb-run).
ViewerStats run_viewer(const Scene& scene, const SceneOptions& scene_options,
                       const WaterSource* water, const ViewerOptions& options);

}  // namespace inkflow
