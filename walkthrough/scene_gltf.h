// The 2.5D scene (walkthrough/scene_builder.h) as glTF layers and a default
// camera (TVCG 2016 Sec. 4.1, written by walkthrough/gltf_export.h).
#pragma once

#include <vector>

#include "walkthrough/gltf_export.h"
#include "walkthrough/scene_builder.h"

namespace inkflow {

/// The scene as glTF layers: background (z = 0), flow plane, objects;
/// x = px * u, y = -py * u, z = (depth + height) * u with u = units_per_pixel.
/// Moving objects are at their painted places, marked "moving" in extras.
std::vector<GltfLayer> scene_layers(const Scene& scene, const SceneOptions& options);

/// A default camera: in front of the painting's centre, seeing all of it.
GltfCamera default_camera(const Scene& scene, const SceneOptions& options);

}  // namespace inkflow
