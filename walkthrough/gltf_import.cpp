#include "walkthrough/gltf_import.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace inkflow {

namespace {

nlohmann::json to_json(const tinygltf::Value& v) {
  if (v.IsObject()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& key : v.Keys()) o[key] = to_json(v.Get(key));
    return o;
  }
  if (v.IsArray()) {
    nlohmann::json a = nlohmann::json::array();
    for (std::size_t k = 0; k < v.ArrayLen(); ++k) a.push_back(to_json(v.Get(static_cast<int>(k))));
    return a;
  }
  if (v.IsBool()) return v.Get<bool>();
  if (v.IsInt()) return v.Get<int>();
  if (v.IsNumber()) return v.GetNumberAsDouble();
  if (v.IsString()) return v.Get<std::string>();
  return nullptr;
}

/// The accessor's values as doubles (float or unsigned int components).
std::vector<double> values(const tinygltf::Model& m, int accessor, const std::string& path) {
  if (accessor < 0 || accessor >= static_cast<int>(m.accessors.size()))
    throw InputError(path, "an accessor index is out of range");
  const auto& a = m.accessors[accessor];
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size()))
    throw InputError(path, "an accessor's buffer view index is out of range");
  const auto& view = m.bufferViews[a.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size()))
    throw InputError(path, "a buffer view's buffer index is out of range");
  const auto& buf = m.buffers[view.buffer].data;
  const int n = tinygltf::GetNumComponentsInType(a.type);
  const int component = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (n < 1 || component < 1)
    throw InputError(path, "an accessor has a type inkflow does not write");
  const std::size_t size = static_cast<std::size_t>(component);
  const std::size_t stride = view.byteStride ? view.byteStride : n * size;
  const std::size_t start = view.byteOffset + a.byteOffset;
  // In long double: a hostile count or offset must not wrap round.
  const long double end =
      static_cast<long double>(view.byteOffset) + a.byteOffset +
      (a.count ? (static_cast<long double>(a.count) - 1) * stride + n * size : 0.0L);
  if (end > static_cast<long double>(buf.size()))
    throw InputError(path, "an accessor runs past its buffer");
  std::vector<double> out;
  out.reserve(a.count * n);
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < n; ++c) {
      const unsigned char* p = buf.data() + start + i * stride + c * size;
      if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        float f;
        std::memcpy(&f, p, 4);
        out.push_back(f);
      } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        out.push_back(u);
      } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        out.push_back(u);
      } else {
        throw InputError(path, "an accessor has a component type inkflow does not write");
      }
    }
  return out;
}

/// The base colour texture of the primitive's material as BGRA.
cv::Mat texture_of(const tinygltf::Model& m, const tinygltf::Primitive& prim,
                   const std::string& path, const std::string& layer) {
  if (prim.material < 0) throw InputError(path, layer + " has no material");
  if (prim.material >= static_cast<int>(m.materials.size()))
    throw InputError(path, layer + "'s material index is out of range");
  const int t = m.materials[prim.material].pbrMetallicRoughness.baseColorTexture.index;
  if (t < 0 || t >= static_cast<int>(m.textures.size()))
    throw InputError(path, layer + " has no texture");
  const int src = m.textures[t].source;
  if (src < 0 || src >= static_cast<int>(m.images.size()))
    throw InputError(path, layer + " has no texture image");
  const auto& img = m.images[src];
  if (img.image.empty() || img.component < 3 || img.component > 4 || img.bits != 8 ||
      img.width <= 0 || img.height <= 0 ||
      img.image.size() != static_cast<std::size_t>(img.width) * img.height * img.component)
    throw InputError(path, layer + "'s texture could not be decoded");
  const cv::Mat raw(img.height, img.width, img.component == 4 ? CV_8UC4 : CV_8UC3,
                    const_cast<unsigned char*>(img.image.data()));
  cv::Mat bgra;
  cv::cvtColor(raw, bgra, img.component == 4 ? cv::COLOR_RGBA2BGRA : cv::COLOR_RGB2BGRA);
  return bgra;
}

}  // namespace

namespace {
/// ex[key] when it is there, else fallback; a value of another type is an
/// InputError naming the file, the layer and the key.
double number_or(const nlohmann::json& ex, const char* key, double fallback,
                 const std::string& path, const std::string& where) {
  if (!ex.is_object() || !ex.contains(key)) return fallback;
  const auto& v = ex[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(path, where + ": \"" + key + "\" must be a finite number");
  return v.get<double>();
}
std::string string_or(const nlohmann::json& ex, const char* key, const std::string& path,
                      const std::string& where) {
  if (!ex.is_object() || !ex.contains(key)) return {};
  if (!ex[key].is_string()) throw InputError(path, where + ": \"" + key + "\" must be a string");
  return ex[key].get<std::string>();
}
bool bool_or(const nlohmann::json& ex, const char* key, const std::string& path,
             const std::string& where) {
  if (!ex.is_object() || !ex.contains(key)) return false;
  if (!ex[key].is_boolean())
    throw InputError(path, where + ": \"" + key + "\" must be true or false");
  return ex[key].get<bool>();
}
}  // namespace

GlbScene read_glb_scene(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "no such file");
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  bool loaded = false;
  try {
    loaded = loader.LoadBinaryFromFile(&m, &err, &warn, path);
  } catch (const std::exception& e) {
    // tinygltf itself indexes some malformed files out of range (vector::at).
    err = e.what();
  }
  if (!loaded) throw InputError(path, "is not a glTF binary (" + (err.empty() ? warn : err) + ")");
  GlbScene out;
  if (!m.scenes.empty()) {
    const int k = m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size())
                      ? m.defaultScene
                      : 0;
    out.extras = to_json(m.scenes[k].extras);
  }
  if (out.extras.is_object() && out.extras.contains("options"))
    out.options.units_per_pixel = number_or(out.extras["options"], "units_per_pixel",
                                            out.options.units_per_pixel, path, "scene options");
  const double u = out.options.units_per_pixel;
  if (!(u > 0)) throw InputError(path, "units_per_pixel must be > 0");
  Scene& sc = out.scene;
  for (const auto& node : m.nodes) {
    if (node.camera >= 0 && node.camera < static_cast<int>(m.cameras.size())) {
      const auto& c = m.cameras[node.camera];
      GltfCamera& g = out.camera;
      if (node.translation.size() == 3)
        g.position = {node.translation[0], node.translation[1], node.translation[2]};
      // The view direction: the rotation applied to -z.
      double q[4] = {0, 0, 0, 1};
      if (node.rotation.size() == 4)
        for (int k = 0; k < 4; ++k) q[k] = node.rotation[k];
      const double x = q[0], y = q[1], z = q[2], w = q[3];
      const double f[3] = {-(2 * (x * z + w * y)), -(2 * (y * z - w * x)),
                           -(1 - 2 * (x * x + y * y))};
      const double d = std::max(1e-6, std::abs(g.position[2]));
      g.target = {g.position[0] + f[0] * d, g.position[1] + f[1] * d, g.position[2] + f[2] * d};
      if (c.type == "perspective") {
        g.yfov_deg = c.perspective.yfov * 180.0 / M_PI;
        g.aspect = c.perspective.aspectRatio;
        g.znear = c.perspective.znear;
        g.zfar = c.perspective.zfar;
      }
      continue;
    }
    if (node.mesh < 0 || node.mesh >= static_cast<int>(m.meshes.size())) continue;
    const nlohmann::json ex = to_json(node.extras);
    const std::string kind = string_or(ex, "kind", path, "node \"" + node.name + "\"");
    const auto& prims = m.meshes[node.mesh].primitives;
    if (prims.empty()) continue;
    const auto& prim = prims[0];
    const std::string layer = "layer \"" + node.name + "\"";
    cv::Mat tex = texture_of(m, prim, path, layer);
    // A cropped texture (gltf_export) goes back to where it lies in the full one.
    if (ex.is_object() && ex.contains("texture_rect") && ex.contains("texture_size")) {
      const auto& r = ex["texture_rect"];
      const auto& sz = ex["texture_size"];
      const bool ok =
          r.is_array() && r.size() == 4 && sz.is_array() && sz.size() == 2 &&
          std::all_of(r.begin(), r.end(), [](const auto& v) { return v.is_number_integer(); }) &&
          sz[0].is_number_integer() && sz[1].is_number_integer();
      if (!ok) throw InputError(path, layer + ": texture_rect/texture_size are not integers");
      const cv::Rect rect(r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>());
      const cv::Size full(sz[0].get<int>(), sz[1].get<int>());
      if (full.width <= 0 || full.height <= 0 || full.width > 65536 || full.height > 65536 ||
          rect.x < 0 || rect.y < 0 || rect.width != tex.cols || rect.height != tex.rows ||
          rect.x + rect.width > full.width || rect.y + rect.height > full.height)
        throw InputError(path, layer + ": its texture_rect does not fit its texture_size");
      cv::Mat whole(full, CV_8UC4, cv::Scalar(0, 0, 0, 0));
      tex.copyTo(whole(rect));
      tex = whole;
    }
    const double z_offset = number_or(ex, "z_offset", 0.0, path, layer);
    if (kind == "background") {
      cv::cvtColor(tex, sc.background, cv::COLOR_BGRA2BGR);
      sc.painting = sc.background;
    } else if (kind == "flow plane") {
      cv::extractChannel(tex, sc.water, 3);
      sc.water_depth = number_or(ex, "depth", 0.0, path, layer);
    } else if (kind == "object") {
      SceneObject ob;
      ob.name = node.name;
      ob.depth = number_or(ex, "depth", 0.0, path, layer);
      ob.moving = bool_or(ex, "moving", path, layer);
      if (ex.contains("outline")) {
        if (!ex["outline"].is_array())
          throw InputError(path, layer + ": \"outline\" must be a list of [x, y]");
        for (const auto& p : ex["outline"]) {
          if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
              !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
            throw InputError(path, layer + ": \"outline\" must be a list of [x, y]");
          ob.outline.push_back({p[0].get<double>(), p[1].get<double>()});
        }
      }
      if (!prim.attributes.count("POSITION")) throw InputError(path, layer + " has no positions");
      const std::vector<double> pos = values(m, prim.attributes.at("POSITION"), path);
      for (std::size_t k = 0; k + 2 < pos.size(); k += 3) {
        ob.mesh.vertices.push_back({pos[k] / u, -pos[k + 1] / u});
        ob.heights.push_back(pos[k + 2] / u - z_offset - ob.depth);
      }
      if (prim.indices < 0) throw InputError(path, layer + " has no indices");
      const std::vector<double> idx = values(m, prim.indices, path);
      const double vertex_count = static_cast<double>(ob.mesh.vertices.size());
      for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
        // Checked as read (an unsigned 32-bit index may not fit an int).
        for (std::size_t j = k; j < k + 3; ++j)
          if (!(idx[j] >= 0 && idx[j] < vertex_count))
            throw InputError(path, layer + " has an index out of range");
        ob.mesh.triangles.push_back(
            {static_cast<int>(idx[k]), static_cast<int>(idx[k + 2]), static_cast<int>(idx[k + 1])});
      }
      ob.mesh.outline = ob.outline;
      ob.texture = tex;
      sc.objects.push_back(std::move(ob));
    }
  }
  if (sc.background.empty())
    throw InputError(path, "is not an inkflow scene (no layer of kind \"background\")");
  if (!sc.water.empty() && sc.water.size() != sc.background.size())
    throw InputError(path, "the flow plane's texture is not the painting's size");
  for (const auto& ob : sc.objects)
    if (ob.texture.size() != sc.background.size())
      throw InputError(path, "object \"" + ob.name + "\"'s texture is not the painting's size");
  return out;
}

}  // namespace inkflow
