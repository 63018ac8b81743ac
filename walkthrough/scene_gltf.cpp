#include "walkthrough/scene_gltf.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace inkflow {

namespace {
// Layers at the same depth would z-fight in other renderers (Blender,
// three.js): the flow plane lies this far in front of its depth and the
// objects farther still, in painting pixels (recorded as z_offset).
constexpr double kFlowPlaneOffset = 0.5;
constexpr double kObjectOffset = 1.0;
}  // namespace

std::vector<GltfLayer> scene_layers(const Scene& sc, const SceneOptions& o) {
  const double u = o.units_per_pixel;
  const double W = sc.painting.cols, H = sc.painting.rows;
  auto quad = [&](const std::string& name, const cv::Rect& r, double z, const cv::Mat& tex,
                  bool blend) {
    GltfLayer l;
    l.name = name;
    const double x0 = r.x, y0 = r.y, x1 = r.x + r.width, y1 = r.y + r.height;
    l.positions = {{x0 * u, -y0 * u, z * u},
                   {x1 * u, -y0 * u, z * u},
                   {x1 * u, -y1 * u, z * u},
                   {x0 * u, -y1 * u, z * u}};
    l.uv = {{x0 / W, y0 / H}, {x1 / W, y0 / H}, {x1 / W, y1 / H}, {x0 / W, y1 / H}};
    l.triangles = {{0, 3, 2}, {0, 2, 1}};  // counter-clockwise seen from +z
    l.texture = tex;
    l.blend = blend;
    return l;
  };
  std::vector<GltfLayer> layers;
  layers.push_back(
      quad("background", {0, 0, sc.painting.cols, sc.painting.rows}, 0.0, sc.background, false));
  layers.back().extras = {{"kind", "background"}, {"depth", 0.0}};
  if (!sc.water.empty() && cv::countNonZero(sc.water) > 0) {
    cv::Mat tex;
    cv::cvtColor(sc.background, tex, cv::COLOR_BGR2BGRA);
    cv::insertChannel(sc.water, tex, 3);
    layers.push_back(quad("flow plane", cv::boundingRect(sc.water),
                          sc.water_depth + kFlowPlaneOffset, tex, true));
    layers.back().extras = {
        {"kind", "flow plane"}, {"depth", sc.water_depth}, {"z_offset", kFlowPlaneOffset}};
  }
  for (const auto& ob : sc.objects) {
    GltfLayer l;
    l.name = ob.name;
    for (std::size_t k = 0; k < ob.mesh.vertices.size(); ++k) {
      const Vec2& v = ob.mesh.vertices[k];
      l.positions.push_back({v.x * u, -v.y * u, (ob.depth + ob.heights[k] + kObjectOffset) * u});
      l.uv.push_back({v.x / W, v.y / H});
    }
    // Positive area in painting pixels (y down) is clockwise seen from +z.
    for (const auto& t : ob.mesh.triangles) l.triangles.push_back({t[0], t[2], t[1]});
    l.texture = ob.texture;
    l.blend = true;
    nlohmann::json outline = nlohmann::json::array();
    for (const Vec2& p : ob.outline) outline.push_back({p.x, p.y});
    l.extras = {{"kind", "object"},
                {"depth", ob.depth},
                {"z_offset", kObjectOffset},
                {"outline", outline},
                {"moving", ob.moving}};
    layers.push_back(std::move(l));
  }
  return layers;
}

GltfCamera default_camera(const Scene& sc, const SceneOptions& o) {
  const double u = o.units_per_pixel;
  const double W = sc.painting.cols * u, H = sc.painting.rows * u;
  GltfCamera c;
  c.yfov_deg = 45;
  c.aspect = W / H;
  const double dist = 0.5 * H / std::tan(0.5 * c.yfov_deg * M_PI / 180.0) * 1.05;
  c.position = {0.5 * W, -0.5 * H, dist};
  c.target = {0.5 * W, -0.5 * H, 0};
  c.znear = 0.01 * dist;
  c.zfar = 10 * dist;
  return c;
}

}  // namespace inkflow
