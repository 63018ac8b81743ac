// A small 2.5D scene for the glTF tests: the background, a flow plane and a
// meshed rock cut out of a painted image, in scene units of 100 px.
#pragma once

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/polygon_mask.h"
#include "walkthrough/gltf_export.h"
#include "walkthrough/object_mesh.h"

namespace inkflow::test {

inline std::vector<GltfLayer> gltf_test_layers() {
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::ellipse(img, {200, 150}, {120, 80}, 0, 0, 360, cv::Scalar(90, 95, 100), cv::FILLED);
  cv::line(img, {110, 120}, {290, 140}, cv::Scalar(30, 30, 30), 3);
  Polyline outline;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    outline.push_back({200 + 125 * std::cos(a), 150 + 85 * std::sin(a)});
  }
  const ObjectMesh rock = mesh_object(img, outline);
  auto quad = [&](const std::string& name, double z, bool blend) {
    GltfLayer l;
    l.name = name;
    l.positions = {{0, 0, z}, {4, 0, z}, {4, -3, z}, {0, -3, z}};
    l.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    l.triangles = {{0, 3, 2}, {0, 2, 1}};  // counter-clockwise seen from +z
    l.texture = img;
    l.blend = blend;
    return l;
  };
  GltfLayer obj;
  obj.name = "rock";
  for (const Vec2& v : rock.vertices) {
    obj.positions.push_back({v.x / 100, -v.y / 100, 1.0});
    obj.uv.push_back({v.x / img.cols, v.y / img.rows});
  }
  // Painting-pixel orientation flips with y: (a, b, c) becomes (a, c, b).
  for (const auto& t : rock.triangles) obj.triangles.push_back({t[0], t[2], t[1]});
  cv::Mat bgra;
  cv::cvtColor(img, bgra, cv::COLOR_BGR2BGRA);
  const cv::Mat alpha = polygon_mask(outline, img.size());
  cv::insertChannel(alpha, bgra, 3);
  obj.texture = bgra;
  obj.extras = {{"depth", 1.0}, {"kind", "object"}};
  // A boat: a small cut-out that moves along a path (a translation animation).
  GltfLayer boat = quad("boat", 0.02, true);
  for (auto& p : boat.positions) p = {0.5 + p[0] / 8, -1.0 + p[1] / 8, p[2]};
  cv::Mat boat_tex;
  cv::cvtColor(img, boat_tex, cv::COLOR_BGR2BGRA);
  cv::Mat boat_alpha = cv::Mat::zeros(img.size(), CV_8U);
  cv::ellipse(boat_alpha, {200, 150}, {180, 60}, 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::insertChannel(boat_alpha, boat_tex, 3);
  boat.texture = boat_tex;
  boat.extras = {{"depth", 2.0}, {"kind", "object"}, {"moving", true}};
  boat.key_times = {0.0, 1.0, 2.5};
  boat.key_translations = {{0, 0, 0}, {1.0, 0.2, 0}, {2.5, 0.0, 0}};
  return {quad("background", 0.0, false), quad("flow plane", 0.01, true), obj, boat};
}

}  // namespace inkflow::test
