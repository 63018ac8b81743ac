#include "walkthrough/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>
#include <opencv2/photo.hpp>

#include "core/error.h"

namespace inkflow {

nlohmann::json SceneOptions::to_json() const {
  return {{"mesh", mesh.to_json()},
          {"idw_power", idw_power},
          {"units_per_pixel", units_per_pixel},
          {"inpaint_radius", inpaint_radius},
          {"outline_epsilon", outline_epsilon}};
}

cv::Mat polygon_mask(const Polyline& outline, cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  std::vector<std::vector<cv::Point>> poly(1);
  for (const Vec2& p : outline) poly[0].emplace_back(cvRound(p.x), cvRound(p.y));
  cv::fillPoly(m, poly, cv::Scalar(255));
  return m;
}

namespace {

void check_on_painting(const Polyline& points, const cv::Mat& painting, const std::string& name) {
  for (const Vec2& p : points)
    if (!(p.x >= 0 && p.y >= 0 && p.x < painting.cols && p.y < painting.rows))
      throw InputError(name, "point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                 ") lies off the " + std::to_string(painting.cols) + "x" +
                                 std::to_string(painting.rows) + " painting");
}

}  // namespace

Polyline scissors_outline(const cv::Mat& painting, const Polyline& points, double epsilon,
                          const std::string& name) {
  if (points.size() < 3) throw InputError(name, "needs at least 3 points round the object");
  check_on_painting(points, painting, name);
  cv::segmentation::IntelligentScissorsMB tool;
  tool.setEdgeFeatureCannyParameters(32, 100);
  tool.setGradientMagnitudeMaxLimit(200);
  tool.applyImage(painting);
  std::vector<cv::Point> path;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const cv::Point a(cvRound(points[k].x), cvRound(points[k].y));
    const cv::Point b(cvRound(points[(k + 1) % points.size()].x),
                      cvRound(points[(k + 1) % points.size()].y));
    tool.buildMap(a);
    std::vector<cv::Point> piece;
    tool.getContour(b, piece, true);  // from a (the source) to b
    if (!piece.empty() && piece.front() != a) std::reverse(piece.begin(), piece.end());
    // Each piece ends where the next begins.
    path.insert(path.end(), piece.begin(), piece.empty() ? piece.end() : piece.end() - 1);
  }
  // Pieces that leave a point and come back along the same pixels (points
  // placed off the edge) make spurs: the outline is the outer boundary of
  // what the path encloses.
  cv::Mat filled = cv::Mat::zeros(painting.size(), CV_8U);
  cv::drawContours(filled, std::vector<std::vector<cv::Point>>{path}, 0, cv::Scalar(255),
                   cv::FILLED);
  cv::morphologyEx(filled, filled, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(filled, outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (outer.empty())
    throw InputError(name, "the points enclose no area along the painting's edges");
  const auto largest = std::max_element(
      outer.begin(), outer.end(),
      [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*largest, simple, epsilon, true);
  Polyline outline;
  for (const auto& p : simple) outline.push_back({p.x + 0.5, p.y + 0.5});
  if (outline.size() < 3 || std::abs(polygon_area(outline)) < 1.0)
    throw InputError(name, "the points enclose no area along the painting's edges");
  if (polygon_self_intersects(outline))
    throw InputError(name,
                     "the outline Intelligent Scissors found crosses itself; add points round the "
                     "object");
  return outline;
}

std::vector<double> idw_heights(const std::vector<Vec2>& points, const Polyline& outline,
                                const std::vector<HeightScribble>& scribbles, double power) {
  std::vector<Vec2> at;
  std::vector<double> h;
  for (const auto& s : scribbles)
    for (const Vec2& p : s.path.size() >= 2 ? resample_polyline(s.path, 2.0) : s.path)
      at.push_back(p), h.push_back(s.height);
  if (at.empty()) return std::vector<double>(points.size(), 0.0);
  Polyline ring = outline;
  if (!ring.empty()) ring.push_back(ring.front());
  for (const Vec2& p : ring.size() >= 2 ? resample_polyline(ring, 2.0) : ring)
    at.push_back(p), h.push_back(0.0);
  std::vector<double> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double num = 0, den = 0;
    bool exact = false;
    for (std::size_t k = 0; k < at.size() && !exact; ++k) {
      const double d = distance(points[i], at[k]);
      if (d < 1e-9) {
        out[i] = h[k];
        exact = true;
        break;
      }
      const double w = 1.0 / std::pow(d, power);
      num += w * h[k], den += w;
    }
    if (!exact) out[i] = num / den;
  }
  return out;
}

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
      check_on_painting(s.polygon, painting, name);
      ob.outline = s.polygon;
    } else {
      ob.outline = scissors_outline(painting, s.scribble, o.outline_epsilon, name);
    }
    for (const auto& h : s.heights) check_on_painting(h.path, painting, name + " height scribble");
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
    layers.push_back(quad("flow plane", cv::boundingRect(sc.water), sc.water_depth, tex, true));
    layers.back().extras = {{"kind", "flow plane"}, {"depth", sc.water_depth}};
  }
  for (const auto& ob : sc.objects) {
    GltfLayer l;
    l.name = ob.name;
    for (std::size_t k = 0; k < ob.mesh.vertices.size(); ++k) {
      const Vec2& v = ob.mesh.vertices[k];
      l.positions.push_back({v.x * u, -v.y * u, (ob.depth + ob.heights[k]) * u});
      l.uv.push_back({v.x / W, v.y / H});
    }
    // Positive area in painting pixels (y down) is clockwise seen from +z.
    for (const auto& t : ob.mesh.triangles) l.triangles.push_back({t[0], t[2], t[1]});
    l.texture = ob.texture;
    l.blend = true;
    nlohmann::json outline = nlohmann::json::array();
    for (const Vec2& p : ob.outline) outline.push_back({p.x, p.y});
    l.extras = {
        {"kind", "object"}, {"depth", ob.depth}, {"outline", outline}, {"moving", ob.moving}};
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
