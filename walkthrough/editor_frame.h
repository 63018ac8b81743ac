// What the three editors (flow, transfer, painterly; issue 17) share in a
// frame (internal to walkthrough/): the script's events at a frame, the
// pointer (scripted or the window's) handed to ImGui, the frame presented
// with the screenshots it asks for, and the window with ImGui around a run.
#pragma once

#include "walkthrough/window_backend.h"

#include <backends/imgui_impl_opengl3.h>

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "walkthrough/flow_editor.h"

namespace inkflow {

/// The events script plays in at frame.
std::vector<const EditorEvent*> events_at(const std::vector<EditorEvent>& script, int frame);

/// An editor's pointer, frame by frame.
struct EditorPointer {
  Vec2 mouse;  ///< window pixels
  bool left = false, right = false, shift = false;
  double wheel = 0;  ///< notches this frame
  bool prev_left = false, prev_right = false;

  /// Starts ImGui's frame with this frame's pointer: the script's mouse and
  /// wheel events when scripted (painting points through to_window), else
  /// the window's cursor, buttons and wheel.
  void begin_frame(WindowBackend& win, bool scripted, const std::vector<const EditorEvent*>& events,
                   const std::function<Vec2(const Vec2&)>& to_window);
  /// Ends the frame: the buttons become the previous ones, the wheel rests.
  void end_frame() { prev_left = left, prev_right = right, wheel = 0; }
  bool pressed() const { return left && !prev_left; }
  bool released() const { return !left && prev_left; }
};

/// Writes the window's pixels to path as a PNG; a failure goes to note.
void write_editor_screenshot(WindowBackend& win, const std::string& path,
                             const std::function<void(const std::string&)>& note);

/// Renders ImGui's frame over the cleared framebuffer and writes the
/// screenshots events ask for (panels included).
void present_editor_frame(WindowBackend& win, const std::vector<const EditorEvent*>& events,
                          const std::function<void(const std::string&)>& note);

/// Opens the window (or, headless, the EGL context) with ImGui and its GL
/// renderer, returns body(window) and closes them in order.
template <class F>
auto run_in_editor_window(const FlowEditorOptions& o, F&& body) {
  if (o.headless && o.max_frames <= 0)
    throw InputError("the editor", "headless needs a frame count (nothing else closes it)");
  ImGuiRun imgui;  // destroyed last
  std::unique_ptr<WindowBackend> win =
      o.headless ? make_headless_window(o.width, o.height)
                 : make_glfw_window(WindowSpec{o.width, o.height, false, o.title});
  ImGui_ImplOpenGL3_Init("#version 330 core");
  struct OpenGl3Shutdown {
    ~OpenGl3Shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
  } imgui_gl;
  return body(*win);
}

}  // namespace inkflow
