#include "walkthrough/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "core/error.h"
#include "core/idw_heights.h"
#include "core/polygon_mask.h"
#include "core/regions.h"
#include "core/scissors_outline.h"

namespace inkflow {

Scene build_scene(const cv::Mat& painting, const std::vector<SceneObjectSpec>& specs,
                  const cv::Mat& water, double water_depth, const SceneOptions& o,
                  const std::string& source) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  Scene sc;
  sc.painting = painting;
  sc.water = water;
  sc.water_depth = water_depth;
  cv::Mat covered = cv::Mat::zeros(painting.size(), CV_8U);
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const SceneObjectSpec& s = specs[k];
    const std::string name = source + ": scene object " + std::to_string(k) + " (" + s.name + ")";
    SceneObject ob;
    ob.name = s.name;
    ob.depth = s.depth;
    if (!s.polygon.empty()) {
      check_points_on_image(s.polygon, painting.cols, painting.rows, name);
      ob.outline = s.polygon;
    } else {
      ob.outline = scissors_outline(painting, s.scribble, o.outline_epsilon, name);
    }
    for (const auto& h : s.heights)
      check_points_on_image(h.path, painting.cols, painting.rows, name + " height scribble");
    ob.mesh = mesh_object(painting, ob.outline, o.mesh, name);
    ob.heights = idw_heights(ob.mesh.vertices, ob.mesh.outline, s.heights, o.idw_power);
    const cv::Mat mask = polygon_mask(ob.mesh.outline, painting.size());
    cv::cvtColor(painting, ob.texture, cv::COLOR_BGR2BGRA);
    cv::insertChannel(mask, ob.texture, 3);
    covered |= mask;
    sc.objects.push_back(std::move(ob));
  }
  if (cv::countNonZero(covered) > 0) {
    cv::dilate(covered, covered, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    cv::inpaint(painting, covered, sc.background, o.inpaint_radius, cv::INPAINT_TELEA);
  } else {
    sc.background = painting.clone();
  }
  return sc;
}

}  // namespace inkflow
