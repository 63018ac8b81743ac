#include "app/pipeline/camera_tour.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/json_lines.h"

namespace inkflow::pipeline {

namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

/// Catmull-Rom through p1 -> p2 (uniform), t in [0, 1].
Vec3 catmull_rom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t) {
  Vec3 out{};
  const double t2 = t * t, t3 = t2 * t;
  for (int k = 0; k < 3; ++k)
    out[k] =
        0.5 * (2 * p1[k] + (-p0[k] + p2[k]) * t + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * t2 +
               (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * t3);
  return out;
}

}  // namespace

SceneCamera CameraTour::at(double t) const {
  const double T = std::max(1e-9, seconds);
  double s = std::fmod(t, T) / T;
  if (s < 0) s += 1;
  SceneCamera c = start;
  switch (path) {
    case TourPath::kDolly: {
      const double w = 0.5 * (1 - std::cos(2 * M_PI * s));  // 0 -> 1 -> 0
      c.position = lerp(start.position, start.target, amount * w);
      return c;
    }
    case TourPath::kOrbit: {
      const double a = amount * M_PI / 180 * std::sin(2 * M_PI * s);
      const double dx = start.position[0] - start.target[0];
      const double dz = start.position[2] - start.target[2];
      c.position[0] = start.target[0] + dx * std::cos(a) + dz * std::sin(a);
      c.position[2] = start.target[2] - dx * std::sin(a) + dz * std::cos(a);
      return c;
    }
    case TourPath::kPan: {
      const double dx = amount * scene_width * std::sin(2 * M_PI * s);
      c.position[0] += dx;
      c.target[0] += dx;
      return c;
    }
    case TourPath::kKeys:
      break;
  }
  INKFLOW_CHECK(!keys.empty());
  const double time = std::clamp(t < 0 ? 0 : std::fmod(t, T + 1e-9), 0.0, keys.back().time);
  std::size_t i = 0;
  while (i + 1 < keys.size() && keys[i + 1].time <= time) ++i;
  if (i + 1 >= keys.size()) return keys.back().camera;
  const double u = (time - keys[i].time) / std::max(1e-12, keys[i + 1].time - keys[i].time);
  const CameraKey& k0 = keys[i == 0 ? 0 : i - 1];
  const CameraKey &k1 = keys[i], &k2 = keys[i + 1];
  const CameraKey& k3 = keys[std::min(keys.size() - 1, i + 2)];
  c = k1.camera;
  c.position = catmull_rom(k0.camera.position, k1.camera.position, k2.camera.position,
                           k3.camera.position, u);
  c.target = catmull_rom(k0.camera.target, k1.camera.target, k2.camera.target, k3.camera.target, u);
  c.fov_deg = k1.camera.fov_deg + (k2.camera.fov_deg - k1.camera.fov_deg) * u;
  return c;
}

CameraTour preset_tour(TourPath path, const SceneCamera& start, double scene_width,
                       double seconds) {
  INKFLOW_CHECK(path != TourPath::kKeys);
  CameraTour t;
  t.path = path;
  t.start = start;
  t.seconds = seconds;
  t.scene_width = scene_width;
  t.amount = path == TourPath::kDolly ? 0.35 : path == TourPath::kOrbit ? 20.0 : 0.15;
  return t;
}

std::optional<TourPath> tour_preset(const std::string& name) {
  if (name == "dolly") return TourPath::kDolly;
  if (name == "orbit") return TourPath::kOrbit;
  if (name == "pan") return TourPath::kPan;
  return std::nullopt;
}

CameraTour read_tour_keys(const std::string& path, double seconds) {
  const JsonDocument doc = read_json_document(path);
  const nlohmann::json& j = doc.value;
  if (!j.is_object() || !j.contains("keys") || !j["keys"].is_array())
    throw InputError(doc.where(""), "expected {\"keys\": [{\"time\": s, \"camera\": [...]}, ...]}");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "keys") throw InputError(doc.where("/" + it.key()), "unknown key");
  CameraTour t;
  t.path = TourPath::kKeys;
  const auto& keys = j["keys"];
  if (keys.size() < 2) throw InputError(doc.where("/keys"), "needs at least 2 keys");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string ptr = "/keys/" + std::to_string(k);
    const auto& e = keys[k];
    if (!e.is_object()) throw InputError(doc.where(ptr), "expected an object");
    for (auto it = e.begin(); it != e.end(); ++it)
      if (it.key() != "time" && it.key() != "camera" && it.key() != "fov")
        throw InputError(doc.where(ptr + "/" + it.key()), "unknown key");
    CameraKey key;
    if (!e.contains("time") || !e["time"].is_number() || !std::isfinite(e["time"].get<double>()))
      throw InputError(doc.where(ptr + "/time"), "expected a number of seconds");
    key.time = e["time"].get<double>();
    if (k == 0 && key.time != 0)
      throw InputError(doc.where(ptr + "/time"), "the first key is at 0");
    if (k > 0 && !(key.time > t.keys.back().time))
      throw InputError(doc.where(ptr + "/time"), "times must increase");
    if (!e.contains("camera") || !e["camera"].is_array() || e["camera"].size() != 6)
      throw InputError(doc.where(ptr + "/camera"), "expected [px, py, pz, tx, ty, tz]");
    std::array<double, 6> v{};
    for (int c = 0; c < 6; ++c) {
      const auto& x = e["camera"][c];
      if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > 1e6)
        throw InputError(doc.where(ptr + "/camera"), "expected six finite numbers");
      v[c] = x.get<double>();
    }
    key.camera.position = {v[0], v[1], v[2]};
    key.camera.target = {v[3], v[4], v[5]};
    if (std::hypot(v[0] - v[3], v[1] - v[4], v[2] - v[5]) < 1e-9)
      throw InputError(doc.where(ptr + "/camera"), "the camera's position is its target");
    if (e.contains("fov")) {
      if (!e["fov"].is_number() || !(e["fov"].get<double>() > 1 && e["fov"].get<double>() < 170))
        throw InputError(doc.where(ptr + "/fov"), "must lie in (1, 170) degrees");
      key.camera.fov_deg = e["fov"].get<double>();
    }
    t.keys.push_back(key);
  }
  t.start = t.keys.front().camera;
  t.seconds = seconds > 0 ? seconds : t.keys.back().time;
  return t;
}

}  // namespace inkflow::pipeline
