// inkflow view: the walk-through viewer of a project's 2.5D scene (issue 5).
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/edit_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/paint_edit_pipeline.h"
#include "app/pipeline/scene_pipeline.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/video_writer.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/flow_editor.h"
#include "walkthrough/gltf_import.h"
#include "walkthrough/viewer.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

namespace {

struct ViewArgs {
  std::string project, size = "1280x720", screenshot = "inkflow_shot.png",
                       record = "inkflow_recording.mp4";
  bool kiosk = false, headless = false, edit = false;
  std::string script, transfer_to, transfer_out, image;
  int frames = 0;
  double fps = 30, loop_seconds = 60;
  std::uint64_t seed = 1;
};

/// --edit: the flow editor on the project (issue 17).
int run_editor(const ViewArgs& a, bool screenshot_given) {
  if (fs::path(a.project).extension() == ".glb")
    throw InputError(a.project, "--edit edits a project file, not a scene.glb");
  if (a.kiosk) throw InputError("--edit", "cannot be a --kiosk");
  if (a.frames < 0) throw InputError("--frames", "must be >= 0");
  if (a.headless && a.frames == 0)
    throw InputError("--headless", "needs --frames N (nothing closes a headless editor)");
  FlowEditorOptions eo;
  const cv::Size size = parse_size(a.size, "--size");
  eo.width = size.width, eo.height = size.height;
  eo.headless = a.headless;
  eo.max_frames = a.frames;
  eo.seed = a.seed;
  if (screenshot_given) {
    check_output_path(a.screenshot);
    eo.screenshot = a.screenshot;
  }
  if (!a.script.empty()) eo.script = read_editor_script(a.script);
  if (!a.image.empty()) {  // the painterly editor: the file is a paint config
    if (screenshot_given) check_not_an_input(a.screenshot, {a.project, a.image});
    for (const EditorEvent& e : eo.script)
      if (e.kind == EditorEvent::Kind::kScreenshot) {
        check_output_path(e.path);
        check_not_an_input(e.path, {a.project, a.image, a.script});
      }
    const PaintEditInputs in = paint_edit_inputs(a.project, a.image);
    eo.title = "inkflow paint edit - " + a.project;
    const PaintEditReport r = run_paint_editor(in, eo);
    std::cout << "view --edit --image: " << r.run.frames << " frames, " << r.renders
              << " paintings, " << r.run.saves << " saves\n";
    return 0;
  }
  const Project p = pipeline::read_project_file(a.project);
  if (screenshot_given) check_not_an_input(a.screenshot, {a.project, p.resolve(p.painting)});
  // Screenshots the script asks for are outputs too.
  for (const EditorEvent& e : eo.script)
    if (e.kind == EditorEvent::Kind::kScreenshot) {
      check_output_path(e.path);
      check_not_an_input(e.path, {a.project, p.resolve(p.painting), a.script});
    }
  StderrProgress progress;
  if (!a.transfer_to.empty() || !a.transfer_out.empty()) {
    if (a.transfer_to.empty() || a.transfer_out.empty())
      throw InputError(a.transfer_to.empty() ? "--transfer-out" : "--transfer-to",
                       "give both --transfer-to TARGET and --transfer-out PROJECT");
    check_output_path(a.transfer_out);
    check_not_an_input(a.transfer_out, {a.project, p.resolve(p.painting), a.transfer_to});
    const TransferEditInputs in =
        transfer_edit_inputs(a.project, a.transfer_to, a.transfer_out, progress);
    eo.title = "inkflow transfer - " + a.project + " -> " + a.transfer_to;
    const TransferEditReport r = run_transfer_editor(in, eo);
    std::cout << "view --edit --transfer-to: " << r.run.frames << " frames, " << r.groups.size()
              << " groups picked, " << r.places.size() << " places, " << r.writes << " writes\n";
    return 0;
  }
  const auto session = open_edit_session(p, a.project, progress);
  eo.title = "inkflow edit - " + a.project;
  eo.fps = a.fps;
  const int loop = static_cast<int>(std::lround(a.loop_seconds * a.fps));
  eo.animate = [path = a.project, loop, seed = a.seed, fps = a.fps](const Project& q) {
    return editor_animation(q, path, loop, seed, fps);
  };
  const FlowEditorReport r = run_flow_editor(*session, eo);
  std::cout << "view --edit: " << r.frames << " frames in " << r.seconds << " s (" << r.fps()
            << " fps), " << r.updates << " field updates (mean "
            << (r.updates ? 1000 * r.update_seconds / r.updates : 0) << " ms), " << r.saves
            << " saves" << (session->history().modified() ? "; unsaved edits dropped" : "") << "\n";
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("view", "Walk through a project's 2.5D scene while its water flows");
  auto a = std::make_shared<ViewArgs>();
  cmd->add_option("project", a->project,
                  "project.json (its \"scene\" section), or a scene.glb `inkflow scene` wrote")
      ->required();
  cmd->add_option("--size", a->size, "window WxH (default 1280x720)");
  cmd->add_flag("--kiosk", a->kiosk, "full screen, no HUD, loops forever (Esc ignored)");
  cmd->add_flag("--headless", a->headless,
                "no window: render --frames frames offscreen (EGL) and save the last as "
                "--screenshot");
  cmd->add_option("--frames", a->frames, "close after this many frames (0: when closed)");
  cmd->add_flag("--edit", a->edit,
                "edit the project's flow by hand: regions, masks, scribbles, whirls, smoothing, "
                "speed (docs/edit.md); Save writes the project file");
  cmd->add_option("--transfer-to", a->transfer_to,
                  "--edit: pick the project's stroke groups and place them on this painting "
                  "(a live Poisson-blended preview); needs --transfer-out");
  cmd->add_option("--transfer-out", a->transfer_out,
                  "--transfer-to: the target project Write makes (inkflow transfer's outputs)");
  cmd->add_option("--image", a->image,
                  "--edit with a paint.json: the image it paints (the painterly editor)");
  cmd->add_option("--script", a->script,
                  "--edit: play mouse, key and panel events from this JSON file (docs/edit.md)");
  auto* shot_opt = cmd->add_option(
      "--screenshot", a->screenshot,
      "where P (and closing after --frames) saves the view (default inkflow_shot.png)");
  cmd->add_option("--record", a->record,
                  "where V records a video of the view (by extension: .mp4, .webm, .mov, .mkv; "
                  "default inkflow_recording.mp4)");
  cmd->add_option("--fps", a->fps, "animation frames per second (default 30)");
  cmd->add_option("--loop-seconds", a->loop_seconds, "the animation loops after this (default 60)");
  cmd->add_option("--seed", a->seed, "random seed of the animation (default 1)");
  return [a, shot_opt]() {
    if (a->edit) return run_editor(*a, shot_opt->count() > 0);
    if (!a->script.empty()) throw InputError("--script", "plays into the editor: add --edit");
    ViewerOptions vo;
    const cv::Size size = parse_size(a->size, "--size");
    vo.width = size.width, vo.height = size.height;
    if (a->frames < 0) throw InputError("--frames", "must be >= 0");
    if (a->headless && a->frames == 0)
      throw InputError("--headless", "needs --frames N (nothing closes a headless viewer)");
    if (a->headless && a->kiosk) throw InputError("--headless", "cannot be a --kiosk");
    if (!(a->fps > 0 && a->fps <= 240)) throw InputError("--fps", "must lie in (0, 240]");
    if (!(a->loop_seconds > 0 && a->loop_seconds <= 3600))
      throw InputError("--loop-seconds", "must lie in (0, 3600]");
    if (!a->screenshot.empty()) check_output_path(a->screenshot);
    if (!a->record.empty()) {
      check_output_path(a->record);
      video_format_for_path(a->record);
    }
    for (const std::string& out : {a->screenshot, a->record})
      if (!out.empty()) check_not_an_input(out, {a->project});
    // A GLB: its layers as written; its water animated from the project it
    // names (beside it), when that is there.
    const bool glb = fs::path(a->project).extension() == ".glb";
    std::optional<GlbScene> from_glb;
    std::string project_file = a->project;
    if (glb) {
      from_glb = read_glb_scene(a->project);
      project_file.clear();
      if (from_glb->extras.is_object() && from_glb->extras.contains("project") &&
          from_glb->extras["project"].is_string()) {
        const fs::path rel = from_glb->extras["project"].get<std::string>();
        const fs::path at = rel.is_absolute() ? rel : fs::path(a->project).parent_path() / rel;
        if (fs::is_regular_file(at)) project_file = at.string();
      }
      if (project_file.empty())
        std::cerr << "view: " << a->project
                  << ": the project it was made from is not beside it; the water stands still\n";
    }
    std::optional<Project> p;
    if (!project_file.empty()) p = pipeline::read_project_file(project_file);
    if (p)
      for (const std::string& out : {a->screenshot, a->record})
        if (!out.empty()) check_not_an_input(out, {p->resolve(p->painting)});
    const SceneOptions so = glb ? from_glb->options : project_scene_options(*p, a->project);
    const Scene scene = glb ? from_glb->scene : project_scene(*p, a->project, so);
    vo.kiosk = a->kiosk;
    vo.headless = a->headless;
    vo.fps = a->fps;
    vo.max_frames = a->frames;
    vo.screenshot = a->screenshot;
    vo.recording = a->record;
    vo.loop_frames = static_cast<int>(std::lround(a->loop_seconds * a->fps));
    vo.title = "inkflow - " + a->project;
    std::unique_ptr<AnimationScene> animation;
    WaterSource water;
    if (p && !scene.water.empty()) {
      StderrProgress progress;
      animation = prepare_animation(*p, project_file, vo.loop_frames, a->seed, progress, a->fps);
      if (animation->painting.size() != scene.painting.size())
        throw InputError(project_file, "its painting is not the size of " + a->project + "'s");
      water.painting = animation->painting;
      water.background = animation->background;
      water.obstacles = animation->keep_out;
      water.ink_share = animation->ink_share;
      if (animation->texture) {
        const TextureFlow* tf = animation->texture.get();
        water.texture = [tf](double frame, cv::Mat& bg) { tf->apply(frame, bg); };
        water.texture_box = tf->box();
      }
      const AnimationScene* an = animation.get();
      water.meshes = [an](double frame) { return an->meshes(frame); };
      const Scene* sc = &scene;
      water.poses = [an, sc](double frame) { return moving_poses(*sc, an, frame); };
    }
    // The scribble tool adds objects to the project file (not to a GLB).
    if (p && !glb) {
      vo.on_scribble = [&p, &a, &so](const Polyline& points) {
        return add_scribbled_object(*p, a->project, so, points);
      };
    }
    const ViewerStats st = run_viewer(scene, so, animation ? &water : nullptr, vo);
    std::cout << "view: " << st.frames << " frames in " << st.seconds << " s (" << st.fps()
              << " fps)\n";
    return 0;
  };
}

}  // namespace inkflow::app
