// glTF round trip (issue 5): what inkflow writes, tinygltf reads back with the
// same meshes, textures with alpha, materials, camera and extras.
#include "walkthrough/gltf_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>

#include "tests/walkthrough/gltf_test_scene.h"

namespace inkflow {
namespace {

TEST(GltfExport, RoundTripsThroughTinygltf) {
  const auto layers = test::gltf_test_layers();
  GltfCamera cam;
  cam.position = {2, -1.5, 6};
  cam.target = {2, -1.5, 0};
  const std::string bytes = glb_bytes(layers, cam, {{"units_per_pixel", 0.01}});
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned int>(bytes.size())))
      << err;
  EXPECT_TRUE(warn.empty()) << warn;
  ASSERT_EQ(m.meshes.size(), layers.size());
  ASSERT_EQ(m.nodes.size(), layers.size() + 1);  // + the camera
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& l = layers[i];
    EXPECT_EQ(m.nodes[i].name, l.name);
    const auto& prim = m.meshes[m.nodes[i].mesh].primitives.at(0);
    const auto& pa = m.accessors[prim.attributes.at("POSITION")];
    ASSERT_EQ(pa.count, l.positions.size());
    const auto& pv = m.bufferViews[pa.bufferView];
    const float* p = reinterpret_cast<const float*>(m.buffers[pv.buffer].data.data() +
                                                    pv.byteOffset + pa.byteOffset);
    for (std::size_t k = 0; k < l.positions.size(); ++k)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[3 * k + c], l.positions[k][c], 1e-6);
    const auto& ia = m.accessors[prim.indices];
    ASSERT_EQ(ia.count, 3 * l.triangles.size());
    const auto& iv = m.bufferViews[ia.bufferView];
    const std::uint32_t* idx = reinterpret_cast<const std::uint32_t*>(
        m.buffers[iv.buffer].data.data() + iv.byteOffset + ia.byteOffset);
    for (std::size_t t = 0; t < l.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(static_cast<int>(idx[3 * t + c]), l.triangles[t][c]);
    // The texture decodes to the layer's image cropped to what the UVs
    // reach (texture_rect in the node's extras), alpha included; opaque
    // layers as JPEG, cut-outs as PNG; every material unlit.
    const auto& mat = m.materials[prim.material];
    EXPECT_EQ(mat.alphaMode, l.blend ? "BLEND" : "OPAQUE");
    EXPECT_TRUE(mat.extensions.count("KHR_materials_unlit")) << l.name;
    const auto& img = m.images[m.textures[mat.pbrMetallicRoughness.baseColorTexture.index].source];
    EXPECT_EQ(img.mimeType, l.blend ? "image/png" : "image/jpeg") << l.name;
    ASSERT_TRUE(m.nodes[i].extras.Has("texture_rect"));
    const auto& tr = m.nodes[i].extras.Get("texture_rect");
    const cv::Rect crop(tr.Get(0).GetNumberAsInt(), tr.Get(1).GetNumberAsInt(),
                        tr.Get(2).GetNumberAsInt(), tr.Get(3).GetNumberAsInt());
    ASSERT_EQ(img.width, crop.width);
    ASSERT_EQ(img.height, crop.height);
    ASSERT_EQ(img.component, 4);
    // The UVs, mapped back through the crop, are the layer's.
    const auto& ua = m.accessors[prim.attributes.at("TEXCOORD_0")];
    const auto& uvv = m.bufferViews[ua.bufferView];
    const float* uv = reinterpret_cast<const float*>(m.buffers[uvv.buffer].data.data() +
                                                     uvv.byteOffset + ua.byteOffset);
    for (std::size_t k = 0; k < l.uv.size(); ++k) {
      EXPECT_NEAR((uv[2 * k] * crop.width + crop.x) / l.texture.cols, l.uv[k].x, 1e-6);
      EXPECT_NEAR((uv[2 * k + 1] * crop.height + crop.y) / l.texture.rows, l.uv[k].y, 1e-6);
      EXPECT_GE(uv[2 * k], 0.0f);
      EXPECT_LE(uv[2 * k], 1.0f);
    }
    const int x = 200, y = 150;  // inside the rock
    ASSERT_TRUE(crop.contains({x, y})) << l.name;
    const unsigned char* in = &img.image[4 * ((y - crop.y) * img.width + (x - crop.x))];
    EXPECT_EQ(in[3], 255);
    EXPECT_NEAR(in[0], l.texture.ptr<uchar>(y)[x * l.texture.channels() + 2], l.blend ? 0 : 6);
    if (l.texture.channels() == 4 && crop.contains({crop.x + 1, crop.y + 1})) {
      // Hidden pixels keep alpha 0 (their colour is bled from the edge).
      cv::Mat alpha;
      cv::extractChannel(l.texture(crop), alpha, 3);
      int hidden = 0, wrong = 0;
      for (int yy = 0; yy < crop.height; ++yy)
        for (int xx = 0; xx < crop.width; ++xx)
          if (alpha.at<uchar>(yy, xx) == 0)
            ++hidden, wrong += img.image[4 * (yy * img.width + xx) + 3] != 0;
      EXPECT_EQ(wrong, 0) << l.name << ": " << hidden << " hidden pixels";
    }
  }
  EXPECT_EQ(m.extensionsUsed, std::vector<std::string>{"KHR_materials_unlit"});
  EXPECT_EQ(m.nodes.back().camera, 0);
  EXPECT_EQ(m.cameras[0].type, "perspective");
  EXPECT_TRUE(m.scenes[0].extras.Has("units_per_pixel"));
  EXPECT_TRUE(m.nodes[2].extras.Has("depth"));
  // The boat's path: one channel on its node's translation, the keys read back.
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& an = m.animations[0];
  ASSERT_EQ(an.channels.size(), 1u);
  EXPECT_EQ(an.channels[0].target_node, 3);
  EXPECT_EQ(an.channels[0].target_path, "translation");
  const auto& smp = an.samplers[an.channels[0].sampler];
  EXPECT_EQ(smp.interpolation, "LINEAR");
  auto floats = [&](int accessor) {
    const auto& a = m.accessors[accessor];
    const auto& v = m.bufferViews[a.bufferView];
    const float* f = reinterpret_cast<const float*>(m.buffers[v.buffer].data.data() + v.byteOffset +
                                                    a.byteOffset);
    const int n = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
    return std::vector<float>(f, f + n * a.count);
  };
  const auto& boat = layers[3];
  const std::vector<float> t = floats(smp.input), xyz = floats(smp.output);
  ASSERT_EQ(t.size(), boat.key_times.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k], boat.key_times[k], 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[3 * k + c], boat.key_translations[k][c], 1e-6);
  }
}

}  // namespace
}  // namespace inkflow
