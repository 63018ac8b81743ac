#include "walkthrough/editor_frame.h"

#include "core/image_io.h"

namespace inkflow {

std::vector<const EditorEvent*> events_at(const std::vector<EditorEvent>& script, int frame) {
  std::vector<const EditorEvent*> out;
  for (const EditorEvent& e : script)
    if (e.frame == frame) out.push_back(&e);
  return out;
}

void EditorPointer::begin_frame(WindowBackend& win, bool scripted,
                                const std::vector<const EditorEvent*>& events,
                                const std::function<Vec2(const Vec2&)>& to_window) {
  using Kind = EditorEvent::Kind;
  ImGui_ImplOpenGL3_NewFrame();
  win.imgui_new_frame();
  ImGuiIO& io = ImGui::GetIO();
  if (!scripted) {
    mouse = win.cursor();
    left = win.button_down(GLFW_MOUSE_BUTTON_LEFT);
    right = win.button_down(GLFW_MOUSE_BUTTON_RIGHT);
    shift = io.KeyShift;
    wheel = io.MouseWheel;
    io.MouseWheel = 0;
  } else {
    for (const EditorEvent* e : events) {
      if (e->kind == Kind::kWheel) wheel += e->wheel;
      if (e->kind != Kind::kMouseDown && e->kind != Kind::kMouseMove && e->kind != Kind::kMouseUp)
        continue;
      mouse = e->in_painting ? to_window(e->position) : e->position;
      shift = e->shift;
      bool& b = e->button == 1 ? right : left;
      if (e->kind == Kind::kMouseDown) b = true;
      if (e->kind == Kind::kMouseUp) b = false;
    }
  }
  io.MousePos = iv(mouse);
  io.MouseDown[0] = left;
  io.MouseDown[1] = right;
  io.MouseWheel += static_cast<float>(wheel);
  ImGui::NewFrame();
}

void write_editor_screenshot(WindowBackend& win, const std::string& path,
                             const std::function<void(const std::string&)>& note) {
  const cv::Size fb = win.framebuffer_size();
  try {
    write_image(path, read_window(fb.width, fb.height));
  } catch (const std::exception& e) {
    note(std::string("screenshot failed: ") + e.what());
  }
}

void present_editor_frame(WindowBackend& win, const std::vector<const EditorEvent*>& events,
                          const std::function<void(const std::string&)>& note) {
  ImGui::Render();
  const cv::Size fb = win.framebuffer_size();
  win.bind_framebuffer();
  glViewport(0, 0, fb.width, fb.height);
  glClearColor(0.16f, 0.16f, 0.17f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  for (const EditorEvent* e : events)
    if (e->kind == EditorEvent::Kind::kScreenshot) write_editor_screenshot(win, e->path, note);
}

}  // namespace inkflow
