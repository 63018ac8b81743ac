// inkflow web: a web exhibit of a project's 2.5D scene (issue 13, "A web
// exhibit"): a folder any static web server or kiosk browser opens, with
// the scene as GLB, the water as a seamlessly looping video mapped on the
// flow plane, walk-through camera controls, fullscreen and an idle camera
// drift, and three.js (pinned by tools/web_viewer's lock file) copied in.
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/cli_parsing.h"
#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/scene_pipeline.h"
#include "app/stderr_progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/video_writer.h"
#include "walkthrough/headless_gl.h"
#include "walkthrough/stroke_renderer.h"

#ifndef INKFLOW_WEB_DIR
#define INKFLOW_WEB_DIR ""
#endif
#ifndef INKFLOW_THREE_DIR
#define INKFLOW_THREE_DIR ""
#endif

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

namespace {

/// The page's own files (index.html, exhibit.js) and three.js's, as built
/// (INKFLOW_WEB_DIR / INKFLOW_THREE_DIR), or from the environment.
fs::path asset_dir(const char* env, const char* built, const std::string& what) {
  const char* e = std::getenv(env);
  const fs::path dir = e && *e ? fs::path(e) : fs::path(built);
  if (dir.empty() || !fs::is_directory(dir))
    throw InputError(what, "not found at '" + dir.string() + "' (set " + env +
                               ", or run scripts/install-deps for three.js)");
  return dir;
}

/// Files of three.js the page imports (three's own folder -> the exhibit's).
const std::pair<const char*, const char*> kThreeFiles[] = {
    {"build/three.module.js", "three/three.module.js"},
    {"build/three.core.js", "three/three.core.js"},
    {"examples/jsm/loaders/GLTFLoader.js", "three/addons/loaders/GLTFLoader.js"},
    {"examples/jsm/utils/BufferGeometryUtils.js", "three/addons/utils/BufferGeometryUtils.js"},
    {"examples/jsm/utils/SkeletonUtils.js", "three/addons/utils/SkeletonUtils.js"},
    {"examples/jsm/controls/OrbitControls.js", "three/addons/controls/OrbitControls.js"},
    {"LICENSE", "three/LICENSE"},
};

}  // namespace

Command add_web_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "web", "Write a web exhibit of a project's 2.5D scene (a folder any web server opens)");
  struct Args {
    std::string project, out;
    double seconds = 10, fps = 30;
    int max_width = 1920;
    double idle = 20;
    std::uint64_t seed = 1;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (its \"scene\" section)")->required();
  cmd->add_option("-o,--output", a->out, "the exhibit folder to write (made; must be new or empty)")
      ->required();
  cmd->add_option("--seconds", a->seconds, "length of the water's loop (default 10)");
  cmd->add_option("--fps", a->fps, "frames per second of the water (default 30)");
  cmd->add_option("--water-width", a->max_width,
                  "largest width of the water's video, pixels (default 1920)");
  cmd->add_option("--idle", a->idle,
                  "seconds without input before the camera drifts (kiosks; 0 = never; default 20)");
  cmd->add_option("--seed", a->seed, "random seed of the animation (default 1)");
  return [a]() {
    if (!(a->seconds > 0 && a->seconds <= 600))
      throw InputError("--seconds", "must lie in (0, 600]");
    if (!(a->fps > 0 && a->fps <= 60)) throw InputError("--fps", "must lie in (0, 60]");
    if (!(a->max_width >= 16 && a->max_width <= 7680))
      throw InputError("--water-width", "must lie in [16, 7680]");
    if (!(a->idle >= 0 && a->idle <= 86400)) throw InputError("--idle", "must lie in [0, 86400]");
    const fs::path out(a->out);
    std::error_code ec;
    if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec)))
      throw InputError(a->out, "exists and is not an empty folder");
    const fs::path web = asset_dir("INKFLOW_WEB_DIR", INKFLOW_WEB_DIR, "the exhibit page");
    const fs::path three = asset_dir("INKFLOW_THREE_DIR", INKFLOW_THREE_DIR, "three.js");
    for (const auto& [from, to] : kThreeFiles)
      if (!fs::is_regular_file(three / from))
        throw InputError("three.js", std::string("has no ") + from + " in " + three.string());
    const Project p = pipeline::read_project_file(a->project);
    const SceneOptions so = project_scene_options(p, a->project);
    const Scene scene = project_scene(p, a->project, so);
    const int frames = std::max(1, static_cast<int>(std::lround(a->seconds * a->fps)));
    StderrProgress progress;
    std::unique_ptr<AnimationScene> animation;
    if (!scene.water.empty())
      animation = prepare_animation(p, a->project, frames, a->seed, progress, a->fps);
    // Built in a temporary folder beside the exhibit, renamed onto it at the end.
    const fs::path parent = fs::absolute(out).parent_path();
    if (!fs::is_directory(parent, ec))
      throw InputError(a->out, "folder " + parent.string() + " does not exist");
    const fs::path tmp =
        parent / ("." + out.filename().string() + ".tmp" + std::to_string(getpid()));
    fs::remove_all(tmp, ec);
    struct Cleanup {
      fs::path dir;
      bool keep = false;
      ~Cleanup() {
        std::error_code e;
        if (!keep) fs::remove_all(dir, e);
      }
    } cleanup{tmp};
    fs::create_directories(tmp / "three" / "addons", ec);
    if (ec) throw InputError(a->out, "could not be made: " + ec.message());
    const SceneGlb glb = scene_glb(p, a->project, scene, so, (out / "scene.glb").string());
    nlohmann::json extras = glb.extras;
    extras.erase("project");  // the exhibit stands alone
    write_glb((tmp / "scene.glb").string(), glb.layers, glb.camera, extras);
    // The water: the flow plane's texture rectangle (its bounds and the
    // GLB's one-pixel margin) at the painting's resolution, at most
    // --water-width wide, looping; WebM (VP9) and MP4 (H.264) for browsers.
    nlohmann::json water = nullptr;
    if (animation) {
      const cv::Rect box = cv::boundingRect(scene.water);
      const cv::Rect rect = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) &
                            cv::Rect(0, 0, scene.painting.cols, scene.painting.rows);
      const double s = std::min(1.0, static_cast<double>(a->max_width) / rect.width);
      const int vw = std::max(2, static_cast<int>(std::lround(rect.width * s)) & ~1);
      const int vh = std::max(2, static_cast<int>(std::lround(rect.height * s)) & ~1);
      HeadlessGlContext gl(vw, vh);
      gl.bind();
      StrokeRenderer strokes(animation->painting, animation->background, animation->keep_out,
                             animation->ink_share);
      cv::Mat base;
      if (animation->texture) base = animation->background.clone();
      const VideoClip clip{vw, vh, a->fps, frames, true};
      VideoWriter webm((tmp / "water.webm").string(), VideoFormat::kVp9, clip);
      VideoWriter mp4((tmp / "water.mp4").string(), VideoFormat::kH264, clip);
      for (int f = 0; f < frames; ++f) {
        gl.bind();
        if (animation->texture) {
          animation->texture->apply(f, base);
          strokes.update_background(base, animation->texture->box());
        }
        strokes.draw(animation->meshes(f), {rect.x, rect.y, rect.width, rect.height});
        const cv::Mat img = gl.read_pixels();
        webm.write(img);
        mp4.write(img);
        if ((f & 7) == 0) progress.report("web", static_cast<double>(f) / frames);
      }
      webm.finish();
      mp4.finish();
      water = {{"videos", {"water.webm", "water.mp4"}},
               {"rect", {rect.x, rect.y, rect.width, rect.height}},
               {"size", {vw, vh}},
               {"seconds", frames / a->fps},
               {"fps", a->fps}};
    }
    progress.report("web", 1.0);
    const GltfCamera& c = glb.camera;
    const nlohmann::json config = {{"scene", "scene.glb"},
                                   {"water", water},
                                   {"camera",
                                    {{"position", {c.position[0], c.position[1], c.position[2]}},
                                     {"target", {c.target[0], c.target[1], c.target[2]}},
                                     {"fov", c.yfov_deg},
                                     {"near", c.znear},
                                     {"far", c.zfar}}},
                                   {"idle_seconds", a->idle},
                                   {"drift_degrees", 8.0},
                                   {"drift_period", 40.0},
                                   {"painting", p.painting},
                                   {"generator", "inkflow web"}};
    write_json_file((tmp / "exhibit.json").string(), config);
    for (const char* f : {"index.html", "exhibit.js"}) {
      fs::copy_file(web / f, tmp / f, ec);
      if (ec) throw InputError((web / f).string(), "could not be copied: " + ec.message());
    }
    for (const auto& [from, to] : kThreeFiles) {
      fs::create_directories((tmp / to).parent_path(), ec);
      fs::copy_file(three / from, tmp / to, ec);
      if (ec) throw InputError((three / from).string(), "could not be copied: " + ec.message());
    }
    if (fs::exists(out, ec)) fs::remove(out, ec);  // the empty folder
    fs::rename(tmp, out, ec);
    if (ec) throw InputError(a->out, "could not be written: " + ec.message());
    cleanup.keep = true;
    std::cout << "web: " << scene.objects.size() << " objects"
              << (water.is_null()
                      ? ", no water"
                      : ", the water looping every " + std::to_string(frames) + " frames")
              << " -> " << a->out << "/index.html\n";
    return 0;
  };
}

}  // namespace inkflow::app
