// The 2.5D scene (TVCG 2016 Sec. 4.1): objects cut out of the painting along
// their outlines (polygons, or scribbled points joined along the painting's
// edges by Intelligent Scissors, core/scissors_outline.h), meshed with their
// edges, lifted by height scribbles (core/idw_heights.h) and set at their own
// depths in front of the background, which has them inpainted away; the
// water is a flow plane at its own depth. As glTF: walkthrough/scene_gltf.h.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/options_schema.h"
#include "core/project.h"
#include "walkthrough/object_mesh.h"

namespace inkflow {

struct SceneOptions {
  ObjectMeshOptions mesh;
  double idw_power = 2.0;         ///< inverse distance weighting exponent
  double units_per_pixel = 0.01;  ///< scene units per painting pixel (glTF)
  double inpaint_radius = 5.0;    ///< cv::inpaint (Telea) for the background, px
  double outline_epsilon = 1.0;   ///< simplification of scissors outlines, px
  nlohmann::json to_json() const { return options_to_json(*this); }

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("mesh", mesh, {"", {}, "object meshes (Sec. 4.1)"});
    v("idw_power", idw_power,
      {"", Range::above(0), "inverse distance weighting exponent of the heights"});
    v("units_per_pixel", units_per_pixel,
      {"units/px", Range::above(0), "scene units per painting pixel (glTF)"});
    v("inpaint_radius", inpaint_radius,
      {"px", Range::at_least(0), "cv::inpaint (Telea) radius for the background"});
    v("outline_epsilon", outline_epsilon,
      {"px", Range::at_least(0), "simplification of scissors outlines"});
  }
};

struct SceneObject {
  std::string name;
  Polyline outline;  ///< painting pixels
  ObjectMesh mesh;
  std::vector<double> heights;  ///< per mesh vertex, painting pixels
  double depth = 0;             ///< painting pixels in front of the background
  cv::Mat texture;              ///< CV_8UC4: the painting, alpha = inside the outline
  bool moving = false;          ///< a boat: it moves over the water (see ObjectPose)
};

struct Scene {
  cv::Mat painting;    ///< CV_8UC3
  cv::Mat background;  ///< the painting with the objects inpainted away
  std::vector<SceneObject> objects;
  cv::Mat water;  ///< CV_8UC1 flow-region mask (255 inside; may be empty)
  double water_depth = 0;
};

/// Builds the scene. water: the flow-region mask (may be empty); source names
/// the project in messages. Throws InputError for a bad object.
Scene build_scene(const cv::Mat& painting, const std::vector<SceneObjectSpec>& objects,
                  const cv::Mat& water, double water_depth, const SceneOptions& options,
                  const std::string& source);

}  // namespace inkflow
