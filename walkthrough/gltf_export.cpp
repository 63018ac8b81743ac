#include "walkthrough/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace inkflow {

namespace {

/// Appends bytes to the one buffer, 4-byte aligned; returns the new view's index.
int add_view(tinygltf::Model& m, const void* data, std::size_t size, int target) {
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  const std::size_t offset = buf.size();
  buf.resize(offset + size);
  std::memcpy(buf.data() + offset, data, size);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = size;
  if (target) v.target = target;
  m.bufferViews.push_back(v);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

/// Appends an accessor of a buffer view; returns its index.
int add_accessor(tinygltf::Model& m, int view, int component, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = to_value(it.value());
    return tinygltf::Value(o);
  }
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& v : j) a.push_back(to_value(v));
    return tinygltf::Value(a);
  }
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  return tinygltf::Value();
}

/// JPEG quality of opaque layers (the background).
constexpr int kJpegQuality = 92;

/// The texture pixels the layer's UVs reach, one pixel of margin for
/// bilinear filtering, clipped to the texture.
cv::Rect used_texture_rect(const GltfLayer& l) {
  double u0 = 1, v0 = 1, u1 = 0, v1 = 0;
  for (const Vec2& t : l.uv)
    u0 = std::min(u0, t.x), v0 = std::min(v0, t.y), u1 = std::max(u1, t.x), v1 = std::max(v1, t.y);
  const int W = l.texture.cols, H = l.texture.rows;
  const int x0 = std::clamp(static_cast<int>(std::floor(u0 * W)) - 1, 0, W - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor(v0 * H)) - 1, 0, H - 1);
  const int x1 = std::clamp(static_cast<int>(std::ceil(u1 * W)) + 1, x0 + 1, W);
  const int y1 = std::clamp(static_cast<int>(std::ceil(v1 * H)) + 1, y0 + 1, H);
  return {x0, y0, x1 - x0, y1 - y0};
}

/// A cut-out whose hidden (alpha 0) pixels take the colour of the nearest
/// visible pixel within a few pixels of the edge (so filtering at the edge
/// shows no dark halo) and the visible pixels' mean colour farther out (so
/// PNG packs the hidden area into almost nothing). bgra: CV_8UC4.
cv::Mat bleed_hidden_colour(const cv::Mat& bgra) {
  constexpr float kBleed = 4.0f;  // pixels
  cv::Mat alpha;
  cv::extractChannel(bgra, alpha, 3);
  cv::Mat out = bgra.clone();
  const cv::Mat hidden = alpha == 0;
  if (cv::countNonZero(hidden) == 0) return out;
  if (cv::countNonZero(alpha) == 0) {
    out.setTo(cv::Scalar(0, 0, 0, 0));
    return out;
  }
  const cv::Scalar mean = cv::mean(bgra, alpha > 0);
  cv::Mat dist, labels;
  cv::distanceTransform(hidden, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Each label is one visible pixel: its colour.
  std::vector<cv::Vec4b> colour_of(static_cast<std::size_t>(bgra.total()) + 1);
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x)
      if (!hidden.at<uchar>(y, x)) colour_of[labels.at<int>(y, x)] = bgra.at<cv::Vec4b>(y, x);
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) {
      if (!hidden.at<uchar>(y, x)) continue;
      cv::Vec4b c = dist.at<float>(y, x) <= kBleed
                        ? colour_of[labels.at<int>(y, x)]
                        : cv::Vec4b(static_cast<uchar>(mean[0]), static_cast<uchar>(mean[1]),
                                    static_cast<uchar>(mean[2]), 0);
      c[3] = 0;
      out.at<cv::Vec4b>(y, x) = c;
    }
  return out;
}

int add_layer(tinygltf::Model& m, const GltfLayer& l) {
  INKFLOW_CHECK(!l.positions.empty() && l.positions.size() == l.uv.size());
  INKFLOW_CHECK(!l.triangles.empty());
  // Positions (with their bounds, which glTF requires), texture coordinates, indices.
  std::vector<float> pos, uv;
  std::vector<double> lo(3, 1e300), hi(3, -1e300);
  for (const auto& p : l.positions)
    for (int k = 0; k < 3; ++k) {
      pos.push_back(static_cast<float>(p[k]));
      lo[k] = std::min(lo[k], static_cast<double>(static_cast<float>(p[k])));
      hi[k] = std::max(hi[k], static_cast<double>(static_cast<float>(p[k])));
    }
  // The texture is cropped to what the UVs reach (the extras' texture_rect
  // says where the crop lies in the layer's texture, for importers).
  const cv::Rect crop = used_texture_rect(l);
  for (const auto& t : l.uv) {
    uv.push_back(static_cast<float>((t.x * l.texture.cols - crop.x) / crop.width));
    uv.push_back(static_cast<float>((t.y * l.texture.rows - crop.y) / crop.height));
  }
  std::vector<std::uint32_t> idx;
  for (const auto& t : l.triangles)
    for (int k : t) {
      INKFLOW_CHECK(k >= 0 && k < static_cast<int>(l.positions.size()));
      idx.push_back(static_cast<std::uint32_t>(k));
    }
  auto accessor = [&](int view, int component, int type, std::size_t count) {
    return add_accessor(m, view, component, type, count);
  };
  const int a_pos = accessor(add_view(m, pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, l.positions.size());
  m.accessors[a_pos].minValues = lo;
  m.accessors[a_pos].maxValues = hi;
  const int a_uv = accessor(add_view(m, uv.data(), uv.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                            TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, l.uv.size());
  const int a_idx =
      accessor(add_view(m, idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
  // The texture: cut-outs as PNG with their hidden colour bled from the
  // edge, opaque layers as JPEG.
  const cv::Mat cropped = l.texture(crop);
  std::vector<uchar> encoded;
  tinygltf::Image img;
  img.name = l.name;
  if (l.blend) {
    cv::Mat rgba;
    if (cropped.channels() == 4)
      rgba = bleed_hidden_colour(cropped);
    else
      cv::cvtColor(cropped, rgba, cv::COLOR_BGR2BGRA);
    if (!cv::imencode(".png", rgba, encoded, {cv::IMWRITE_PNG_COMPRESSION, 9}))
      throw ProcessingError(l.name + ": PNG encoding failed");
    img.mimeType = "image/png";
  } else {
    cv::Mat bgr;
    if (cropped.channels() == 4)
      cv::cvtColor(cropped, bgr, cv::COLOR_BGRA2BGR);
    else
      bgr = cropped;
    if (!cv::imencode(".jpg", bgr, encoded, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality}))
      throw ProcessingError(l.name + ": JPEG encoding failed");
    img.mimeType = "image/jpeg";
  }
  img.bufferView = add_view(m, encoded.data(), encoded.size(), 0);
  m.images.push_back(img);
  tinygltf::Texture tex;
  tex.source = static_cast<int>(m.images.size()) - 1;
  tex.sampler = 0;
  m.textures.push_back(tex);
  tinygltf::Material mat;
  mat.name = l.name;
  mat.pbrMetallicRoughness.baseColorTexture.index = static_cast<int>(m.textures.size()) - 1;
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 1.0;
  mat.alphaMode = l.blend ? "BLEND" : "OPAQUE";
  mat.doubleSided = true;
  // A painting is not lit: its colours are shown as they are.
  mat.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  m.materials.push_back(mat);
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = a_pos;
  prim.attributes["TEXCOORD_0"] = a_uv;
  prim.indices = a_idx;
  prim.material = static_cast<int>(m.materials.size()) - 1;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = l.name;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = l.name;
  node.mesh = static_cast<int>(m.meshes.size()) - 1;
  nlohmann::json extras = l.extras.is_object() ? l.extras : nlohmann::json::object();
  extras["texture_rect"] = {crop.x, crop.y, crop.width, crop.height};
  extras["texture_size"] = {l.texture.cols, l.texture.rows};
  node.extras = to_value(extras);
  m.nodes.push_back(node);
  return static_cast<int>(m.nodes.size()) - 1;
}

/// A unit quaternion (x, y, z, w) turning the camera's -z axis towards target.
std::vector<double> look_at(const Vec3& eye, const Vec3& target) {
  double f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  const double n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  if (n < 1e-12) return {0, 0, 0, 1};
  for (double& v : f) v /= n;
  // Yaw round y, then pitch round x: -z -> f.
  const double yaw = std::atan2(-f[0], -f[2]), pitch = std::asin(std::clamp(f[1], -1.0, 1.0));
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  // q = q_yaw * q_pitch
  return {cy * sp, sy * cp, -sy * sp, cy * cp};
}

}  // namespace

std::string glb_bytes(const std::vector<GltfLayer>& layers, const GltfCamera& cam,
                      const nlohmann::json& extras) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "inkflow";
  m.extensionsUsed.push_back("KHR_materials_unlit");
  m.buffers.resize(1);
  tinygltf::Sampler s;
  s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  s.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  s.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  m.samplers.push_back(s);
  tinygltf::Scene scene;
  scene.name = "inkflow scene";
  tinygltf::Animation anim;
  anim.name = "moving objects";
  for (const auto& l : layers) {
    const int node = add_layer(m, l);
    scene.nodes.push_back(node);
    if (l.key_times.empty()) continue;
    INKFLOW_CHECK_EQ(l.key_times.size(), l.key_translations.size());
    std::vector<float> t, xyz;
    for (std::size_t k = 0; k < l.key_times.size(); ++k) {
      INKFLOW_CHECK(k == 0 || l.key_times[k] > l.key_times[k - 1]);
      t.push_back(static_cast<float>(l.key_times[k]));
      for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>(l.key_translations[k][c]));
    }
    const int in = add_accessor(m, add_view(m, t.data(), t.size() * 4, 0),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, t.size());
    m.accessors[in].minValues = {t.front()};
    m.accessors[in].maxValues = {t.back()};
    const int out =
        add_accessor(m, add_view(m, xyz.data(), xyz.size() * 4, 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                     TINYGLTF_TYPE_VEC3, l.key_translations.size());
    tinygltf::AnimationSampler smp;
    smp.input = in;
    smp.output = out;
    smp.interpolation = "LINEAR";
    anim.samplers.push_back(smp);
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
    ch.target_node = node;
    ch.target_path = "translation";
    anim.channels.push_back(ch);
  }
  if (!anim.channels.empty()) m.animations.push_back(anim);
  tinygltf::Camera c;
  c.type = "perspective";
  c.name = "default";
  c.perspective.yfov = cam.yfov_deg * M_PI / 180.0;
  c.perspective.aspectRatio = cam.aspect;
  c.perspective.znear = cam.znear;
  c.perspective.zfar = cam.zfar;
  m.cameras.push_back(c);
  tinygltf::Node cn;
  cn.name = "default camera";
  cn.camera = 0;
  cn.translation = {cam.position[0], cam.position[1], cam.position[2]};
  cn.rotation = look_at(cam.position, cam.target);
  m.nodes.push_back(cn);
  scene.nodes.push_back(static_cast<int>(m.nodes.size()) - 1);
  if (!extras.empty()) scene.extras = to_value(extras);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true))
    throw ProcessingError("glTF: the scene could not be serialised");
  return out.str();
}

void write_glb(const std::string& path, const std::vector<GltfLayer>& layers,
               const GltfCamera& camera, const nlohmann::json& extras) {
  const std::string bytes = glb_bytes(layers, camera, extras);
  write_atomically(path, [&](const std::string& tmp) { write_bytes_checked(tmp, bytes, path); });
}

}  // namespace inkflow
