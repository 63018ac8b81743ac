// `inkflow view scene.glb` (issue 5): a scene written as GLB reads back as
// the same scene (meshes, heights, depths, textures, water, moving flags).
#include "walkthrough/gltf_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "walkthrough/scene_gltf.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

Scene test_scene() {
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(210, 225, 235));
  cv::ellipse(img, {200, 150}, {100, 70}, 0, 0, 360, cv::Scalar(90, 95, 100), cv::FILLED);
  cv::ellipse(img, {80, 270}, {20, 8}, 0, 0, 360, cv::Scalar(40, 45, 50), cv::FILLED);
  SceneObjectSpec rock, boat;
  rock.name = "rock";
  boat.name = "boat";
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    rock.polygon.push_back({200 + 104 * std::cos(a), 150 + 74 * std::sin(a)});
    boat.polygon.push_back({80 + 23 * std::cos(a), 270 + 11 * std::sin(a)});
  }
  rock.depth = 80;
  rock.heights = {{{{190, 150}, {210, 150}}, 30.0}};
  boat.depth = 7;
  cv::Mat water = cv::Mat::zeros(img.size(), CV_8U);
  water(cv::Rect(0, 240, 400, 60)).setTo(255);
  Scene sc = build_scene(img, {rock, boat}, water, 5, SceneOptions(), "test.json");
  sc.objects[1].moving = true;
  return sc;
}

TEST(GltfImport, ASceneReadsBackFromItsGlb) {
  const Scene sc = test_scene();
  SceneOptions o;
  o.units_per_pixel = 0.02;
  const fs::path file = fs::temp_directory_path() / "inkflow_import_test.glb";
  write_glb(file.string(), scene_layers(sc, o), default_camera(sc, o), {{"options", o.to_json()}});
  const GlbScene g = read_glb_scene(file.string());
  EXPECT_NEAR(g.options.units_per_pixel, 0.02, 1e-12);
  EXPECT_EQ(g.scene.background.size(), sc.background.size());
  cv::Mat d;
  cv::absdiff(g.scene.background, sc.background, d);
  // The background is a JPEG: close, not exact.
  EXPECT_LT(cv::mean(d)[0], 1.5);
  EXPECT_LT(cv::norm(d, cv::NORM_INF), 40);
  EXPECT_EQ(cv::countNonZero(g.scene.water != sc.water), 0);
  EXPECT_NEAR(g.scene.water_depth, 5, 1e-6);
  ASSERT_EQ(g.scene.objects.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const SceneObject &a = sc.objects[k], &b = g.scene.objects[k];
    EXPECT_EQ(b.name, a.name);
    EXPECT_NEAR(b.depth, a.depth, 1e-9);
    EXPECT_EQ(b.moving, a.moving);
    ASSERT_EQ(b.mesh.vertices.size(), a.mesh.vertices.size());
    double worst = 0, worst_h = 0;
    for (std::size_t v = 0; v < a.mesh.vertices.size(); ++v) {
      worst = std::max(worst, distance(a.mesh.vertices[v], b.mesh.vertices[v]));
      worst_h = std::max(worst_h, std::abs(a.heights[v] - b.heights[v]));
    }
    EXPECT_LT(worst, 1e-3);  // float positions
    EXPECT_LT(worst_h, 1e-3);
    EXPECT_EQ(b.mesh.triangles, a.mesh.triangles);
    ASSERT_EQ(b.outline.size(), a.outline.size());
    // Cut-outs are PNG: the visible pixels and every alpha exact (hidden
    // pixels' colour is bled from the edge).
    cv::absdiff(a.texture, b.texture, d);
    cv::Mat alpha_a, alpha_b;
    cv::extractChannel(a.texture, alpha_a, 3);
    cv::extractChannel(b.texture, alpha_b, 3);
    EXPECT_EQ(cv::countNonZero(alpha_a != alpha_b), 0);
    d.setTo(cv::Scalar::all(0), alpha_a == 0);
    EXPECT_EQ(cv::countNonZero(d.reshape(1)), 0);
  }
  // The camera comes back looking where it looked.
  const GltfCamera c = default_camera(sc, o);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(g.camera.position[k], c.position[k], 1e-9);
    EXPECT_NEAR(g.camera.target[k], c.target[k], 1e-6);
  }
  EXPECT_NEAR(g.camera.yfov_deg, c.yfov_deg, 1e-6);
  // And the scene's layers are the same again.
  const auto la = scene_layers(sc, o), lb = scene_layers(g.scene, g.options);
  ASSERT_EQ(la.size(), lb.size());
  for (std::size_t k = 0; k < la.size(); ++k) {
    EXPECT_EQ(lb[k].name, la[k].name);
    EXPECT_EQ(lb[k].triangles, la[k].triangles);
  }
}

TEST(GltfImport, BadFilesNameThemselves) {
  const fs::path dir = fs::temp_directory_path();
  const std::string junk = (dir / "inkflow_junk.glb").string();
  std::ofstream(junk) << "not a glb";
  for (const std::string& f : {junk, (dir / "inkflow_missing.glb").string()}) {
    try {
      read_glb_scene(f);
      FAIL() << f;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
  // A valid GLB that is no inkflow scene (no background layer).
  const Scene sc = test_scene();
  auto layers = scene_layers(sc, SceneOptions());
  layers.erase(layers.begin());
  const std::string other = (dir / "inkflow_other.glb").string();
  write_glb(other, layers, default_camera(sc, SceneOptions()), {});
  try {
    read_glb_scene(other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not an inkflow scene"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace inkflow
