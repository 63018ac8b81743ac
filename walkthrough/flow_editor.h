// The interactive flow editor (issue 17; TVCG 2016 Sec. 5.1–5.3, the
// painterly papers' interactive sessions): the painting in a window with
// Dear ImGui panels over it, where a designer draws flow rectangles and
// polygons, paints and erases obstacle, freeze and water masks with a brush,
// drags scribbles that push the water (direction = the drag's tangent, speed
// from the drag's speed), places whirls and radiant centres with a click
// and a drag (radius = the drag's reach, spin = the way it turns), toggles
// the Navier–Stokes stage, whirl detection and the tensor and Laplacian
// smoothers, sets a global speed, and sees the field (LIC, arrows or
// drifting particles) update live; every edit can be undone and redone, and
// Save writes the project file atomically. Every edit replays from a script
// of mouse, key and panel events at given frames, headless (EGL), so tests
// compare the saved project and screenshots.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/edit_session.h"
#include "core/field/flow_grid.h"
#include "walkthrough/viewer.h"

namespace inkflow {

/// One scripted input event, played in at its frame (0 = the first drawn).
struct EditorEvent {
  enum class Kind { kMouseDown, kMouseMove, kMouseUp, kWheel, kKey, kPanel, kScreenshot };
  int frame = 0;
  Kind kind = Kind::kMouseMove;
  /// Mouse events: where, in painting pixels (at) or window pixels (window).
  Vec2 position;
  bool in_painting = true;
  int button = 0;    ///< 0 = left, 1 = right
  double wheel = 0;  ///< kWheel: notches (+ = zoom in)
  std::string key;   ///< kKey: "z", "y", "s", "escape", "enter", "backspace", "delete", ...
  bool ctrl = false, shift = false;
  std::string panel;     ///< kPanel: the widget's name (docs/edit.md lists them)
  nlohmann::json value;  ///< kPanel: its new value (none for buttons)
  std::string path;      ///< kScreenshot: the PNG to write (after the frame is drawn)
};

/// Reads a script {"events": [{"frame": 3, "mouse": "down", "at": [x, y]},
/// {"frame": 4, "key": "z", "ctrl": true}, {"frame": 5, "panel": "tool",
/// "value": "whirl"}, {"frame": 6, "screenshot": "shot.png"}, ...]}. Throws
/// InputError naming the file, the event and the key for anything else.
std::vector<EditorEvent> read_editor_script(const std::string& path);

/// The water of one project animated (the `animate` pipeline's strokes,
/// background and moving texture), and whatever keeps it alive.
struct AnimatedWater {
  WaterSource source;
  std::shared_ptr<const void> owner;
};

struct FlowEditorOptions {
  int width = 1280, height = 720;  ///< window pixels
  /// No window: an offscreen EGL context; input only from script; set max_frames.
  bool headless = false;
  int max_frames = 0;      ///< > 0: close after this many frames (tests, bench)
  std::string screenshot;  ///< written when the editor closes ("" = none)
  std::string title = "inkflow edit";
  std::vector<EditorEvent> script;
  /// Live updates while a gesture drags: the solver starts from the last
  /// field and takes at most this many steps (the full field follows on release).
  int drag_steps = 40;
  /// Hide the panels and the field overlay (the bench's in-run reference).
  bool bare = false;
  int particles = 1500;    ///< drifting particles of the particle overlay
  std::uint64_t seed = 1;  ///< their random starts
  /// Prepares the stroke animation of a project (the app's animate
  /// pipeline; may take seconds): "play" shows it over the painting and
  /// prepares it again when the project changes. Empty: "play" is off.
  std::function<std::shared_ptr<const AnimatedWater>(const Project& project)> animate;
  double fps = 30;  ///< the animation's frames per second
};

struct FlowEditorReport {
  int frames = 0;
  double seconds = 0;
  int updates = 0;            ///< fields built
  double update_seconds = 0;  ///< their total time
  double max_update_seconds = 0;
  int saves = 0;
  /// Each frame's wall time, seconds (drawing, input and, with a script, the
  /// field updates of its edits).
  std::vector<double> frame_seconds;
  FlowGrid field;                  ///< the last field shown
  std::vector<std::string> notes;  ///< what the status line said, in order
  double fps() const { return seconds > 0 ? frames / seconds : 0; }
};

/// Runs the editor on session until it is closed (Esc with no gesture, the
/// window, a "quit" panel event or max_frames). With a script, updates are
/// computed in the frame of the edit (reproducible); without, on a worker
/// thread while the window keeps drawing. Throws ProcessingError when no
/// window or GL context can be made.
FlowEditorReport run_flow_editor(EditSession& session, const FlowEditorOptions& options);

}  // namespace inkflow
