// Reading an inkflow scene back from its glTF binary (issue 5: `inkflow view
// scene.glb`): the layers `inkflow scene` wrote (background, flow plane,
// objects with their depths, outlines and heights) become a Scene again, so
// the viewer draws a GLB as it draws a project.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "walkthrough/scene_builder.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow {

struct GlbScene {
  Scene scene;           ///< painting = the background (its size is the painting's)
  SceneOptions options;  ///< units_per_pixel as written
  GltfCamera camera;     ///< the default camera in the file
  nlohmann::json extras = nlohmann::json::object();  ///< the glTF scene's extras
};

/// Reads a GLB written by write_glb from scene_layers: node extras "kind"
/// (background, flow plane, object), "depth" (px), "outline" and "moving";
/// positions x = px u, y = -py u, z = (depth + height) u. Throws InputError
/// naming path when the file is missing, is not glTF binary, or is not an
/// inkflow scene (no background layer, a layer without its texture).
GlbScene read_glb_scene(const std::string& path);

}  // namespace inkflow
