#include "core/synth/synthetic_flow.h"

#include <cmath>
#include <complex>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow {

Vec2 SyntheticFlow::whirl_velocity(const Vec2& p) const {
  if (!whirl) return {0.0, 0.0};
  const SynthWhirl& w = *whirl;
  const Vec2 d = p - w.centre;
  const double r2 = dot(d, d);
  const double rc2 = w.core_radius * w.core_radius;
  if (r2 < 1e-12) return {0.0, 0.0};
  // Lamb–Oseen: v_theta = A * rc / r * (1 - exp(-r^2 / rc^2)), A = strength * speed / 0.638
  // so that the peak tangential speed is strength * speed.
  const double r = std::sqrt(r2);
  const double a = w.strength * speed / 0.638;
  const double vt = a * w.core_radius / r * (1.0 - std::exp(-r2 / rc2));
  const double env_r = w.envelope * w.core_radius;
  const double env = std::exp(-r2 / (env_r * env_r));
  return perp(d / r) * (w.spin * vt * env);
}

Vec2 SyntheticFlow::velocity(const Vec2& p) const {
  using C = std::complex<double>;
  const C z(p.x, p.y);
  const C e(direction.x, -direction.y);  // e^{-i theta}
  // dw/dz = U e^{-i theta} - sum U e^{i theta} R^2 / (z - z_k)^2 ;  u - i v = dw/dz
  C dw = speed * e;
  for (const auto& r : rocks) {
    const C zk(r.centre.x, r.centre.y);
    const C dz = z - zk;
    if (std::norm(dz) <= r.radius * r.radius) return {0.0, 0.0};
    dw -= speed * std::conj(e) * (r.radius * r.radius) / (dz * dz);
  }
  Vec2 v{dw.real(), -dw.imag()};
  return v + whirl_velocity(p);
}

nlohmann::json SyntheticFlow::to_json() const {
  nlohmann::json j;
  j["direction"] = {direction.x, direction.y};
  j["speed"] = speed;
  j["rocks"] = nlohmann::json::array();
  for (const auto& r : rocks)
    j["rocks"].push_back({{"centre", {r.centre.x, r.centre.y}}, {"radius", r.radius}});
  if (whirl) {
    j["whirl"] = {{"centre", {whirl->centre.x, whirl->centre.y}},
                  {"core_radius", whirl->core_radius},
                  {"strength", whirl->strength},
                  {"spin", whirl->spin},
                  {"envelope", whirl->envelope}};
  } else {
    j["whirl"] = nullptr;
  }
  return j;
}

SyntheticFlow SyntheticFlow::from_json(const nlohmann::json& j, const std::string& source) {
  SyntheticFlow f;
  const auto dir = json_points(nlohmann::json::array({json_array(j, "direction", source)}),
                               source + ": direction");
  f.direction = normalized(dir[0]);
  f.speed = json_number(j, "speed", source);
  for (const auto& r : json_array(j, "rocks", source)) {
    const auto c = json_points(nlohmann::json::array({json_array(r, "centre", source + ": rocks")}),
                               source + ": rocks");
    f.rocks.push_back({c[0], json_number(r, "radius", source + ": rocks")});
  }
  if (j.contains("whirl") && j["whirl"].is_object()) {
    const auto& w = j["whirl"];
    SynthWhirl sw;
    const auto c = json_points(nlohmann::json::array({json_array(w, "centre", source + ": whirl")}),
                               source + ": whirl");
    sw.centre = c[0];
    sw.core_radius = json_number(w, "core_radius", source + ": whirl");
    sw.strength = json_number(w, "strength", source + ": whirl");
    sw.spin = json_int(w, "spin", source + ": whirl");
    if (w.contains("envelope")) sw.envelope = json_number(w, "envelope", source + ": whirl");
    f.whirl = sw;
  }
  return f;
}

}  // namespace inkflow
