#include "core/painterly/paint_config.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/json_lines.h"

namespace inkflow {

namespace {

const char* const kVersionKey = "inkflow_paint";

}  // namespace

nlohmann::json PaintConfig::to_json() const {
  nlohmann::json j = options_to_json(globals);
  j[kVersionKey] = 1;
  j["merge"] = merge;
  j["default"] = options_to_json(defaults);
  j["regions"] = nlohmann::json::array();
  for (std::size_t k = 0; k < selectors.size(); ++k) {
    nlohmann::json r = options_to_json(settings[k]);
    const RegionSelector& s = selectors[k];
    if (!s.ids.empty()) r["ids"] = s.ids;
    if (!s.seeds.empty()) {
      r["seed"] = nlohmann::json::array();
      for (const auto& p : s.seeds) r["seed"].push_back({p.x, p.y});
      r["g"] = s.g;
    }
    if (!s.mask.empty()) r["mask"] = s.mask;
    if (!settings[k].vortex.particles.empty()) {
      r["particles"] = nlohmann::json::array();
      for (const auto& q : settings[k].vortex.particles)
        r["particles"].push_back({q.position.x, q.position.y, q.strength});
    }
    j["regions"].push_back(r);
  }
  return j;
}

namespace {
PaintConfig config_from_document(const JsonDocument& doc);
}  // namespace

PaintConfig read_paint_config(const std::string& path) {
  return config_from_document(read_json_document(path));
}

PaintConfig paint_config_from_json(const nlohmann::json& config, const std::string& path) {
  JsonDocument doc;
  doc.path = path;
  doc.value = config;
  return config_from_document(doc);
}

namespace {

PaintConfig config_from_document(const JsonDocument& doc) {
  const std::string& path = doc.path;
  const nlohmann::json& j = doc.value;
  if (!j.is_object()) throw InputError(doc.where(""), "a paint config is a JSON object");
  if (!j.contains(kVersionKey) || !j[kVersionKey].is_number_integer() ||
      j[kVersionKey].get<int>() != 1)
    throw InputError(doc.where(""), "needs \"inkflow_paint\": 1 (this inkflow reads version 1)");
  PaintConfig c;
  c.file = path;
  nlohmann::json globals = j;
  for (const char* k : {kVersionKey, "regions", "merge", "default"}) globals.erase(k);
  c.globals = options_from_json<PaintGlobals>(globals, OptionsSource(doc, ""));
  if (j.contains("merge")) {
    const auto& m = j["merge"];
    if (!m.is_array()) throw InputError(doc.where("/merge"), "expected [[id, id, ...], ...]");
    for (std::size_t k = 0; k < m.size(); ++k) {
      const std::string ptr = "/merge/" + std::to_string(k);
      if (!m[k].is_array() || m[k].size() < 2)
        throw InputError(doc.where(ptr), "expected a list of at least two region ids");
      std::vector<int> set;
      for (const auto& id : m[k]) {
        if (!id.is_number_integer() || id.get<int>() < 0)
          throw InputError(doc.where(ptr), "region ids are non-negative integers");
        set.push_back(id.get<int>());
      }
      c.merge.push_back(set);
    }
  }
  if (j.contains("default"))
    c.defaults = options_from_json<RegionPaint>(j["default"], OptionsSource(doc, "/default"));
  if (j.contains("regions")) {
    const auto& rs = j["regions"];
    if (!rs.is_array()) throw InputError(doc.where("/regions"), "expected a list of regions");
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const std::string ptr = "/regions/" + std::to_string(k);
      const auto& r = rs[k];
      if (!r.is_object()) throw InputError(doc.where(ptr), "expected an object");
      RegionSelector sel;
      sel.where = doc.where(ptr);
      int kinds = 0;
      if (r.contains("id")) {
        if (!r["id"].is_number_integer() || r["id"].get<int>() < 0)
          throw InputError(doc.where(ptr + "/id"), "expected a region id (an integer >= 0)");
        sel.ids = {r["id"].get<int>()};
        ++kinds;
      }
      if (r.contains("ids")) {
        if (!r["ids"].is_array() || r["ids"].empty())
          throw InputError(doc.where(ptr + "/ids"), "expected a list of region ids");
        for (const auto& id : r["ids"]) {
          if (!id.is_number_integer() || id.get<int>() < 0)
            throw InputError(doc.where(ptr + "/ids"), "region ids are integers >= 0");
          sel.ids.push_back(id.get<int>());
        }
        ++kinds;
      }
      if (r.contains("seed")) {
        const auto& s = r["seed"];
        if (!s.is_array() || s.empty())
          throw InputError(doc.where(ptr + "/seed"), "expected seed pixels [[x, y], ...]");
        for (const auto& p : s) {
          if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() ||
              !p[1].is_number_integer())
            throw InputError(doc.where(ptr + "/seed"), "a seed pixel is [x, y] (integers)");
          sel.seeds.emplace_back(p[0].get<int>(), p[1].get<int>());
        }
        if (r.contains("g")) {
          if (!r["g"].is_number() || !(r["g"].get<double>() >= 0))
            throw InputError(doc.where(ptr + "/g"), "expected a number >= 0");
          sel.g = r["g"].get<double>();
        }
        ++kinds;
      } else if (r.contains("g")) {
        throw InputError(doc.where(ptr + "/g"), "g bounds a grown region: give \"seed\" too");
      }
      if (r.contains("mask")) {
        if (!r["mask"].is_string() || r["mask"].get<std::string>().empty())
          throw InputError(doc.where(ptr + "/mask"), "expected a mask PNG's path");
        const std::filesystem::path m = r["mask"].get<std::string>();
        sel.mask = m.is_absolute() ? m.string() : (folder / m).string();
        ++kinds;
      }
      if (kinds != 1)
        throw InputError(doc.where(ptr),
                         "choose the region by one of \"id\", \"ids\", \"seed\" or \"mask\"");
      nlohmann::json rest = r;
      for (const char* key : {"id", "ids", "seed", "g", "mask", "particles"}) rest.erase(key);
      c.selectors.push_back(sel);
      c.settings.push_back(
          options_from_json<RegionPaint>(rest, OptionsSource(doc, ptr), c.defaults));
      if (r.contains("particles")) {
        const auto& ps = r["particles"];
        const std::string pp = ptr + "/particles";
        if (!ps.is_array() || ps.size() > 10000)
          throw InputError(doc.where(pp),
                           "expected at most 10000 particles [[x, y, strength], ...]");
        for (const auto& q : ps) {
          if (!q.is_array() || q.size() != 3 || !q[0].is_number() || !q[1].is_number() ||
              !q[2].is_number())
            throw InputError(doc.where(pp), "a particle is [x, y, strength] (numbers)");
          const VortexParticle v{{q[0].get<double>(), q[1].get<double>()}, q[2].get<double>()};
          if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
              !(std::abs(v.strength) <= 1e6))
            throw InputError(doc.where(pp), "a particle's place is finite and |strength| <= 1e6");
          c.settings.back().vortex.particles.push_back(v);
        }
      }
    }
  }
  return c;
}

}  // namespace

}  // namespace inkflow
