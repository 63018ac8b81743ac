// glTF 2.0 binary (GLB) export of the 2.5D scene (issue 5): one node per
// layer (objects, the flow plane, the background), each a textured mesh with
// its PNG embedded in a buffer view (no data URIs, which the Khronos
// validator warns about in a GLB), alpha-blended materials, a default
// perspective camera, the scene's parameters in `extras`, and an animation
// that carries the moving objects (boats) along their paths.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// A point in the scene: metres-free scene units, glTF axes (x right, y up,
/// z towards the viewer).
using Vec3 = std::array<double, 3>;

/// One textured layer of the scene.
struct GltfLayer {
  std::string name;
  std::vector<Vec3> positions;                ///< scene units
  std::vector<Vec2> uv;                       ///< texture coordinates, [0, 1], v down
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from +z (front)
  cv::Mat texture;                            ///< CV_8UC4 BGRA (alpha: the cut-out) or CV_8UC3
  bool blend = true;                          ///< alphaMode BLEND (else OPAQUE)
  nlohmann::json extras = nlohmann::json::object();  ///< e.g. the object's depth and outline
  /// A moving object's path: the node's translation (scene units) at times
  /// (seconds, increasing), one glTF animation channel with LINEAR
  /// interpolation. Empty: the layer stands still.
  std::vector<double> key_times;
  std::vector<Vec3> key_translations;
};

struct GltfCamera {
  Vec3 position{0, 0, 10};
  Vec3 target{0, 0, 0};
  double yfov_deg = 45;
  double aspect = 16.0 / 9.0;
  double znear = 0.01;
  double zfar = 1000;
};

/// The GLB file's bytes. extras: the scene's parameters (written into the
/// glTF scene's extras).
std::string glb_bytes(const std::vector<GltfLayer>& layers, const GltfCamera& camera,
                      const nlohmann::json& extras);

/// Writes the GLB atomically (temporary file + rename); InputError naming
/// path when it cannot be written.
void write_glb(const std::string& path, const std::vector<GltfLayer>& layers,
               const GltfCamera& camera, const nlohmann::json& extras);

}  // namespace inkflow
