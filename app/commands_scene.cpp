// inkflow scene: the 2.5D scene of a project (TVCG 2016 Sec. 4.1) as glTF 2.0 binary.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/scene_pipeline.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/project.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/gltf_export.h"
#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow::app {

using namespace pipeline;

namespace fs = std::filesystem;

Command add_scene_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("scene", "Build a project's 2.5D scene and write it as glTF (.glb)");
  struct Args {
    std::string project, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("project", a->project, "project.json (its \"scene\" section)")->required();
  cmd->add_option("-o,--output", a->out, "scene.glb to write")->required();
  return [a]() {
    check_output_path(a->out);
    if (fs::path(a->out).extension() != ".glb") throw InputError(a->out, "must end in .glb");
    const Project p = pipeline::read_project_file(a->project);
    check_not_an_input(a->out, project_inputs(p, a->project));
    const SceneOptions so = project_scene_options(p, a->project);
    const Scene scene = project_scene(p, a->project, so);
    const SceneGlb glb = scene_glb(p, a->project, scene, so, a->out);
    const int moving = glb.moving;
    write_glb(a->out, glb.layers, glb.camera, glb.extras);
    std::size_t triangles = 0;
    double min_angle = 180;
    for (const auto& ob : scene.objects) {
      triangles += ob.mesh.triangles.size();
      min_angle = std::min(min_angle, ob.mesh.min_angle_deg());
    }
    std::cout << "scene: " << scene.objects.size() << " objects"
              << (triangles == 0
                      ? std::string()
                      : " (" + std::to_string(triangles) + " triangles, smallest angle " +
                            std::to_string(static_cast<int>(min_angle)) + " deg)")
              << (moving == 1  ? ", 1 moving along its path"
                  : moving > 1 ? ", " + std::to_string(moving) + " moving along their paths"
                               : "")
              << (scene.water.empty() ? "" : ", a flow plane") << ", the background -> " << a->out
              << "\n";
    return 0;
  };
}

}  // namespace inkflow::app
