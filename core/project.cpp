#include "core/project.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/json_io.h"
#include "core/json_lines.h"
#include "core/polygon_mask.h"

namespace inkflow {

namespace fs = std::filesystem;

std::string Project::resolve(const std::string& relative) const {
  if (relative.empty()) return relative;
  const fs::path p(relative);
  if (p.is_absolute() || file.empty()) return relative;
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

namespace {

nlohmann::json object_json(const ProjectObject& o) {
  return {{"name", o.name},     {"path", points_to_json(o.path)},
          {"start", o.start},   {"duration", o.duration},
          {"radius", o.radius}, {"loop", o.loop}};
}

nlohmann::json scene_object_json(const SceneObjectSpec& o) {
  nlohmann::json h = nlohmann::json::array();
  for (const auto& s : o.heights)
    h.push_back({{"path", points_to_json(s.path)}, {"height", s.height}});
  return {{"name", o.name},
          {"polygon", points_to_json(o.polygon)},
          {"scribble", points_to_json(o.scribble)},
          {"depth", o.depth},
          {"heights", h}};
}

nlohmann::json scribble_json(const Scribble& s) {
  return {{"path", points_to_json(s.path)}, {"speed", s.speed}, {"radius", s.radius}};
}

nlohmann::json brush_json(const MaskStroke& b) {
  return {{"path", points_to_json(b.path)}, {"radius", b.radius}, {"erase", b.erase}};
}

nlohmann::json brushes_json(const std::vector<MaskStroke>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& b : v) a.push_back(brush_json(b));
  return a;
}

nlohmann::json whirl_json(const CirculatingRegion& w) {
  return {{"centre", {w.centre.x, w.centre.y}},
          {"radius", w.radius},
          {"spin", w.spin > 0 ? "clockwise" : "counterclockwise"},
          {"radiant", w.radiant}};
}

/// The schema every project is checked against: a full default project,
/// with one example element in each list.
nlohmann::json project_schema() {
  Project p;
  nlohmann::json j = p.to_json();
  j["regions"] = nlohmann::json::array({{0, 0, 1, 1}});
  j["polygons"] = nlohmann::json::array({nlohmann::json::array({{0.0, 0.0}})});
  j["obstacles"]["polygons"] = j["polygons"];
  j["water"]["polygons"] = j["polygons"];
  j["objects"] = nlohmann::json::array({object_json(ProjectObject{})});
  j["scribbles"] = nlohmann::json::array({scribble_json(Scribble{})});
  MaskStroke brush;
  brush.path = {{0, 0}};
  j["water"]["brush"] = nlohmann::json::array({brush_json(brush)});
  j["obstacles"]["brush"] = j["water"]["brush"];
  j["freeze"]["polygons"] = j["polygons"];
  j["freeze"]["brush"] = j["water"]["brush"];
  j["whirls"] = nlohmann::json::array({whirl_json(CirculatingRegion{})});
  SceneObjectSpec example;
  example.heights.push_back({});
  j["scene"]["objects"] = nlohmann::json::array({scene_object_json(example)});
  j["scene"]["objects"][0]["polygon"] = j["polygons"][0];
  j["scene"]["objects"][0]["scribble"] = j["polygons"][0];
  j["scene"]["objects"][0]["heights"][0]["path"] = j["polygons"][0];
  j["scene"]["options"] = nlohmann::json();  // read by the caller's check
  // The stage sections are read by their options' schemas (with lines).
  j["extraction"] = nlohmann::json();
  j["field"] = nlohmann::json();
  j["animation"] = nlohmann::json();
  j["transfer"] = nlohmann::json();  // a record, read as written
  return j;
}

}  // namespace

nlohmann::json Project::to_json() const {
  nlohmann::json j;
  j["inkflow_project"] = kVersion;
  j["painting"] = painting;
  j["regions"] = nlohmann::json::array();
  for (const auto& r : regions) j["regions"].push_back({r.x, r.y, r.width, r.height});
  j["polygons"] = nlohmann::json::array();
  for (const auto& p : polygons) j["polygons"].push_back(points_to_json(p));
  j["water"] = {{"polygons", nlohmann::json::array()}};
  for (const auto& p : water_polygons) j["water"]["polygons"].push_back(points_to_json(p));
  if (!water_brush.empty()) j["water"]["brush"] = brushes_json(water_brush);
  j["obstacles"] = {{"mask", obstacle_mask},
                    {"polygons", nlohmann::json::array()},
                    {"extracted", extracted_obstacles}};
  for (const auto& p : obstacle_polygons) j["obstacles"]["polygons"].push_back(points_to_json(p));
  if (!obstacle_brush.empty()) j["obstacles"]["brush"] = brushes_json(obstacle_brush);
  if (!freeze_polygons.empty() || !freeze_brush.empty()) {
    j["freeze"] = {{"polygons", nlohmann::json::array()}, {"brush", brushes_json(freeze_brush)}};
    for (const auto& p : freeze_polygons) j["freeze"]["polygons"].push_back(points_to_json(p));
  }
  j["direction"] = {field.direction.x, field.direction.y};
  j["relation"] = to_string(field.relation);
  j["objects"] = nlohmann::json::array();
  for (const auto& o : objects) j["objects"].push_back(object_json(o));
  j["scribbles"] = nlohmann::json::array();
  for (const auto& s : scribbles) j["scribbles"].push_back(scribble_json(s));
  if (!whirls.empty()) {
    j["whirls"] = nlohmann::json::array();
    for (const auto& w : whirls) j["whirls"].push_back(whirl_json(w));
  }
  j["strokes"] = strokes;
  j["scene"] = {{"objects", nlohmann::json::array()}, {"water_depth", water_depth}};
  if (!scene_options.empty()) j["scene"]["options"] = scene_options;
  for (const auto& o : scene_objects) j["scene"]["objects"].push_back(scene_object_json(o));
  j["extraction"] = extraction;
  nlohmann::json f = field.to_json();
  f.erase("direction");  // the project's own keys
  f.erase("relation");
  j["field"] = f;
  j["animation"] = options_to_json(animation);
  if (!transfer.empty()) j["transfer"] = transfer;
  return j;
}

Project read_project(const std::string& path, const ProjectChecks& checks) {
  const JsonDocument doc = read_json_document(path);
  const nlohmann::json& j = doc.value;
  if (!j.is_object()) throw InputError(doc.where(""), "a project file is a JSON object");
  if (!j.contains("inkflow_project"))
    throw InputError(doc.where(""),
                     "missing \"inkflow_project\": " + std::to_string(Project::kVersion));
  check_against_schema(doc, "", j, project_schema());
  if (j.at("inkflow_project").get<double>() != Project::kVersion)
    throw InputError(doc.where("/inkflow_project"),
                     "this inkflow reads version " + std::to_string(Project::kVersion));
  Project p;
  p.file = path;
  if (!j.contains("painting") || j.at("painting").get<std::string>().empty())
    throw InputError(doc.where("/painting"), "names no painting");
  p.painting = j.at("painting").get<std::string>();
  auto points = [&](const nlohmann::json& v, const std::string& ptr) {
    try {
      return json_points(v, doc.where(ptr));
    } catch (const InputError&) {
      throw;
    }
  };
  if (j.contains("regions"))
    for (std::size_t k = 0; k < j["regions"].size(); ++k) {
      const auto& r = j["regions"][k];
      const std::string ptr = "/regions/" + std::to_string(k);
      if (r.size() != 4) throw InputError(doc.where(ptr), "expected [x, y, width, height]");
      for (const auto& v : r)
        if (!v.is_number_integer()) throw InputError(doc.where(ptr), "expected four integers");
      p.regions.push_back({r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>()});
      if (p.regions.back().empty()) throw InputError(doc.where(ptr), "is empty");
    }
  if (j.contains("polygons"))
    for (std::size_t k = 0; k < j["polygons"].size(); ++k)
      p.polygons.push_back(points(j["polygons"][k], "/polygons/" + std::to_string(k)));
  if (j.contains("water") && j["water"].contains("polygons"))
    for (std::size_t k = 0; k < j["water"]["polygons"].size(); ++k)
      p.water_polygons.push_back(
          points(j["water"]["polygons"][k], "/water/polygons/" + std::to_string(k)));
  // Brush strokes: a path of at least one point and a positive radius.
  auto brushes = [&](const nlohmann::json& list, const std::string& ptr) {
    std::vector<MaskStroke> out;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto& v = list[k];
      const std::string at = ptr + "/" + std::to_string(k);
      MaskStroke b;
      if (!v.contains("path")) throw InputError(doc.where(at), "needs a \"path\"");
      b.path = points(v["path"], at + "/path");
      if (b.path.empty()) throw InputError(doc.where(at + "/path"), "needs at least 1 point");
      if (v.contains("radius")) b.radius = v["radius"].get<double>();
      if (!(b.radius > 0 && b.radius <= 10000))
        throw InputError(doc.where(at + "/radius"), "must lie in (0, 10000] pixels");
      if (v.contains("erase")) b.erase = v["erase"].get<bool>();
      out.push_back(std::move(b));
    }
    return out;
  };
  if (j.contains("water") && j["water"].contains("brush"))
    p.water_brush = brushes(j["water"]["brush"], "/water/brush");
  if (j.contains("freeze")) {
    const auto& f = j["freeze"];
    if (f.contains("polygons"))
      for (std::size_t k = 0; k < f["polygons"].size(); ++k)
        p.freeze_polygons.push_back(
            points(f["polygons"][k], "/freeze/polygons/" + std::to_string(k)));
    if (f.contains("brush")) p.freeze_brush = brushes(f["brush"], "/freeze/brush");
  }
  if (j.contains("whirls"))
    for (std::size_t k = 0; k < j["whirls"].size(); ++k) {
      const auto& v = j["whirls"][k];
      const std::string ptr = "/whirls/" + std::to_string(k);
      CirculatingRegion w;
      if (!v.contains("centre")) throw InputError(doc.where(ptr), "needs a \"centre\"");
      const Polyline c = points(nlohmann::json::array({v["centre"]}), ptr + "/centre");
      w.centre = c[0];
      if (!v.contains("radius")) throw InputError(doc.where(ptr), "needs a \"radius\"");
      w.radius = v["radius"].get<double>();
      if (!(w.radius >= 2 && w.radius <= 10000))
        throw InputError(doc.where(ptr + "/radius"), "must lie in [2, 10000] pixels");
      if (v.contains("spin")) {
        const std::string spin = v["spin"].get<std::string>();
        if (spin != "clockwise" && spin != "counterclockwise")
          throw InputError(
              doc.where(ptr + "/spin"),
              "expected \"clockwise\" or \"counterclockwise\", found \"" + spin + "\"");
        w.spin = spin == "clockwise" ? 1 : -1;
      }
      if (v.contains("radiant")) w.radiant = v["radiant"].get<bool>();
      p.whirls.push_back(w);
    }
  if (j.contains("obstacles")) {
    const auto& o = j["obstacles"];
    if (o.contains("brush")) p.obstacle_brush = brushes(o["brush"], "/obstacles/brush");
    if (o.contains("mask")) p.obstacle_mask = o["mask"].get<std::string>();
    if (o.contains("extracted")) p.extracted_obstacles = o["extracted"].get<bool>();
    if (o.contains("polygons"))
      for (std::size_t k = 0; k < o["polygons"].size(); ++k)
        p.obstacle_polygons.push_back(
            points(o["polygons"][k], "/obstacles/polygons/" + std::to_string(k)));
  }
  if (j.contains("field")) {
    for (const char* own : {"direction", "relation"})
      if (j["field"].is_object() && j["field"].contains(own))
        throw InputError(doc.where(std::string("/field/") + own),
                         "is the project's own key: give it at the top level");
    p.field = FieldOptions().with_json(j["field"], OptionsSource(doc, "/field"));
  }
  // The global direction and relation are the project's own keys.
  nlohmann::json global = nlohmann::json::object();
  for (const char* own : {"direction", "relation"})
    if (j.contains(own)) global[own] = j[own];
  p.field = p.field.with_json(global, OptionsSource(doc, ""));
  if (j.contains("animation"))
    p.animation =
        options_from_json<AnimationOptions>(j["animation"], OptionsSource(doc, "/animation"));
  if (j.contains("objects"))
    for (std::size_t k = 0; k < j["objects"].size(); ++k) {
      const auto& v = j["objects"][k];
      const std::string ptr = "/objects/" + std::to_string(k);
      ProjectObject ob;
      if (v.contains("name")) ob.name = v["name"].get<std::string>();
      if (!v.contains("path")) throw InputError(doc.where(ptr), "needs a \"path\"");
      ob.path = points(v["path"], ptr + "/path");
      if (ob.path.size() < 2) throw InputError(doc.where(ptr + "/path"), "needs at least 2 points");
      if (v.contains("start")) ob.start = v["start"].get<double>();
      if (v.contains("duration")) ob.duration = v["duration"].get<double>();
      if (v.contains("radius")) ob.radius = v["radius"].get<double>();
      if (v.contains("loop")) ob.loop = v["loop"].get<bool>();
      // Bounded (issue 18): a tiny duration or a huge radius made huge speeds
      // and integer overflows in the solver.
      if (!(ob.duration >= 0.01 && ob.duration <= 1e6))
        throw InputError(doc.where(ptr + "/duration"), "must lie in [0.01, 1000000] seconds");
      if (!(ob.radius > 0 && ob.radius <= 10000))
        throw InputError(doc.where(ptr + "/radius"), "must lie in (0, 10000] pixels");
      if (!(std::abs(ob.start) <= 1e6))
        throw InputError(doc.where(ptr + "/start"), "must lie in [-1000000, 1000000] seconds");
      p.objects.push_back(std::move(ob));
    }
  if (j.contains("scribbles"))
    for (std::size_t k = 0; k < j["scribbles"].size(); ++k) {
      const auto& v = j["scribbles"][k];
      const std::string ptr = "/scribbles/" + std::to_string(k);
      Scribble s;
      if (!v.contains("path")) throw InputError(doc.where(ptr), "needs a \"path\"");
      s.path = points(v["path"], ptr + "/path");
      if (s.path.size() < 2) throw InputError(doc.where(ptr + "/path"), "needs at least 2 points");
      if (v.contains("speed")) s.speed = v["speed"].get<double>();
      if (v.contains("radius")) s.radius = v["radius"].get<double>();
      if (const auto bad = scribble_value_problem(s))
        throw InputError(doc.where(ptr + "/" + bad->first), bad->second);
      p.scribbles.push_back(std::move(s));
    }
  if (j.contains("strokes")) p.strokes = j["strokes"].get<std::string>();
  if (j.contains("transfer")) {
    if (!j["transfer"].is_object())
      throw InputError(doc.where("/transfer"), "expected an object (inkflow transfer's record)");
    p.transfer = j["transfer"];
  }
  if (j.contains("scene")) {
    const auto& sc = j["scene"];
    if (sc.contains("water_depth")) p.water_depth = sc["water_depth"].get<double>();
    if (sc.contains("options")) {
      if (checks.scene_options)
        checks.scene_options(sc["options"], OptionsSource(doc, "/scene/options"));
      p.scene_options = sc["options"];
    }
    if (sc.contains("objects"))
      for (std::size_t k = 0; k < sc["objects"].size(); ++k) {
        const auto& v = sc["objects"][k];
        const std::string ptr = "/scene/objects/" + std::to_string(k);
        SceneObjectSpec o;
        if (v.contains("name")) o.name = v["name"].get<std::string>();
        if (v.contains("polygon")) o.polygon = points(v["polygon"], ptr + "/polygon");
        if (v.contains("scribble")) o.scribble = points(v["scribble"], ptr + "/scribble");
        if (o.polygon.empty() == o.scribble.empty())
          throw InputError(doc.where(ptr), "give either a \"polygon\" or a \"scribble\"");
        if (!o.polygon.empty() && o.polygon.size() < 3)
          throw InputError(doc.where(ptr + "/polygon"), "needs at least 3 points");
        if (!o.scribble.empty() && o.scribble.size() < 3)
          throw InputError(doc.where(ptr + "/scribble"),
                           "needs at least 3 points round the object");
        if (v.contains("depth")) o.depth = v["depth"].get<double>();
        if (!std::isfinite(o.depth) || o.depth < 0)
          throw InputError(doc.where(ptr + "/depth"), "must be >= 0");
        if (v.contains("heights"))
          for (std::size_t h = 0; h < v["heights"].size(); ++h) {
            const auto& hv = v["heights"][h];
            const std::string hp = ptr + "/heights/" + std::to_string(h);
            HeightScribble hs;
            if (!hv.contains("path")) throw InputError(doc.where(hp), "needs a \"path\"");
            hs.path = points(hv["path"], hp + "/path");
            if (hv.contains("height")) hs.height = hv["height"].get<double>();
            if (!std::isfinite(hs.height))
              throw InputError(doc.where(hp + "/height"), "must be finite");
            o.heights.push_back(std::move(hs));
          }
        p.scene_objects.push_back(std::move(o));
      }
  }
  if (j.contains("extraction")) {
    if (checks.extraction) checks.extraction(j["extraction"], OptionsSource(doc, "/extraction"));
    p.extraction = j["extraction"];
  }
  return p;
}

cv::Mat project_freeze_mask(const Project& p, cv::Size size) {
  if (p.freeze_polygons.empty() && p.freeze_brush.empty()) return {};
  cv::Mat m = polygons_mask(p.freeze_polygons, size);
  paint_brush(m, p.freeze_brush);
  return m;
}

FieldEdits project_field_edits(const Project& p, cv::Size size) {
  FieldEdits e;
  e.scribbles = p.scribbles;
  e.whirls = p.whirls;
  e.freeze = project_freeze_mask(p, size);
  return e;
}

void write_project(const std::string& path, const Project& project) {
  write_json_file(path, project.to_json(), 2);
}

}  // namespace inkflow
