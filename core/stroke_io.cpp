#include "core/stroke_io.h"

#include <algorithm>

#include <cmath>

#include "core/error.h"
#include "core/json_io.h"

namespace inkflow {
namespace {
double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(round3(x));
  return a;
}

std::vector<double> numbers_from(const nlohmann::json& v, const std::string& source) {
  if (!v.is_array()) throw InputError(source, "expected an array of numbers");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number())
      throw InputError(source + "[" + std::to_string(i) + "]", "expected a number");
    out.push_back(v[i].get<double>());
  }
  return out;
}

nlohmann::json rect_to_json(const Rect& r) {
  return {r.x, r.y, r.width, r.height};
}
}  // namespace

nlohmann::json bspline_to_json(const BSpline& s) {
  return {{"degree", s.degree},
          {"knots", numbers(s.knots)},
          {"control_points", points_to_json(s.control_points)}};
}

BSpline bspline_from_json(const nlohmann::json& v, const std::string& source) {
  BSpline s;
  s.degree = json_int(v, "degree", source);
  s.control_points =
      json_points(json_array(v, "control_points", source), source + ": control_points");
  if (s.degree < 1 || s.degree > 5) throw InputError(source + ": degree", "must be 1..5");
  if (v.contains("knots")) {
    s.knots = numbers_from(v["knots"], source + ": knots");
  } else {  // clamped uniform
    const int n = static_cast<int>(s.control_points.size());
    for (int i = 0; i <= s.degree; ++i) s.knots.push_back(0.0);
    for (int i = 1; i < n - s.degree; ++i)
      s.knots.push_back(static_cast<double>(i) / (n - s.degree));
    for (int i = 0; i <= s.degree; ++i) s.knots.push_back(1.0);
  }
  if (s.control_points.size() < static_cast<std::size_t>(s.degree + 1) ||
      s.knots.size() != s.control_points.size() + s.degree + 1)
    throw InputError(source, "expected " + std::to_string(s.control_points.size() + s.degree + 1) +
                                 " knots for " + std::to_string(s.control_points.size()) +
                                 " control points of degree " + std::to_string(s.degree) +
                                 " but got " + std::to_string(s.knots.size()));
  for (std::size_t k = 1; k < s.knots.size(); ++k)
    if (s.knots[k] < s.knots[k - 1])
      throw InputError(source + ": knots", "must not descend (knot " + std::to_string(k) +
                                               " is below knot " + std::to_string(k - 1) + ")");
  if (!(s.knots[s.degree] < s.knots[s.control_points.size()]))
    throw InputError(source + ": knots", "span an empty parameter range");
  return s;
}

nlohmann::json strokes_to_json(const StrokeSet& set) {
  nlohmann::json doc;
  doc["format"] = "inkflow.strokes";
  doc["version"] = 1;
  doc["image"] = {{"width", set.image_width}, {"height", set.image_height}};
  if (!set.painting.empty()) doc["painting"] = set.painting;
  doc["regions"] = nlohmann::json::array();
  for (const auto& r : set.regions) doc["regions"].push_back(rect_to_json(r));
  doc["polygons"] = nlohmann::json::array();
  for (const auto& p : set.polygons) doc["polygons"].push_back(points_to_json(p));
  doc["strokes"] = nlohmann::json::array();
  for (const auto& s : set.strokes) {
    nlohmann::json j;
    j["id"] = s.id;
    j["skeleton"] = points_to_json(s.skeleton);
    j["width"] = numbers(s.width);
    j["ink"] = numbers(s.ink);
    j["connection_points"] = s.connection_points;
    j["skeleton_path"] = bspline_to_json(s.skeleton_path);
    j["flow_path"] = bspline_to_json(s.flow_path);
    nlohmann::json tris = nlohmann::json::array();
    for (const auto& t : s.flesh.triangles) tris.push_back({t[0], t[1], t[2]});
    nlohmann::json uv = nlohmann::json::array();
    for (const auto& p : s.flesh.uv)
      uv.push_back({std::round(p.x * 1e6) / 1e6, std::round(p.y * 1e6) / 1e6});
    j["flesh"] = {{"vertices", points_to_json(s.flesh.vertices)},
                  {"uv", uv},
                  {"skeletal", points_to_json(s.flesh.skeletal)},
                  {"triangles", tris}};
    j["length"] = round3(s.length);
    j["mean_width"] = round3(s.mean_width);
    j["ink_density"] = round3(s.ink_density);
    j["dry_brush_ratio"] = round3(s.dry_brush_ratio);
    j["oscillation"] = {{"frequency", std::round(s.oscillation.frequency * 1e6) / 1e6},
                        {"magnitude", round3(s.oscillation.magnitude)},
                        {"waves", round3(s.oscillation.waves)}};
    j["water"] = s.water;
    if (s.net_arc) j["net_arc"] = true;
    doc["strokes"].push_back(j);
  }
  doc["obstacles"] = nlohmann::json::array();
  for (const auto& o : set.obstacles) {
    doc["obstacles"].push_back({{"id", o.id},
                                {"outline", points_to_json(o.outline)},
                                {"area", round3(o.area)},
                                {"max_width", round3(o.max_width)},
                                {"bounds", rect_to_json(o.bounds)}});
  }
  doc["params"] = set.params;
  return doc;
}

StrokeSet strokes_from_json(const nlohmann::json& doc, const std::string& source) {
  StrokeSet set;
  if (!doc.is_object()) throw InputError(source, "expected a JSON object at the top level");
  const auto& image =
      doc.contains("image") ? doc["image"] : throw InputError(source + ": image", "missing");
  set.image_width = json_int(image, "width", source + ": image");
  set.image_height = json_int(image, "height", source + ": image");
  if (set.image_width <= 0 || set.image_height <= 0)
    throw InputError(source + ": image", "width and height must be positive");
  if (doc.contains("painting") && doc["painting"].is_string()) set.painting = doc["painting"];
  if (doc.contains("regions")) {
    for (const auto& r : json_array(doc, "regions", source)) {
      if (!r.is_array() || r.size() != 4)
        throw InputError(source + ": regions", "each region must be [x, y, w, h]");
      for (const auto& v : r)
        if (!v.is_number_integer() || v.get<long long>() < -(1 << 30) ||
            v.get<long long>() > (1 << 30))
          throw InputError(source + ": regions", "each region must be [x, y, w, h] in pixels");
      set.regions.push_back({r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>()});
    }
  }
  if (doc.contains("polygons")) {
    const auto& polys = json_array(doc, "polygons", source);
    for (std::size_t i = 0; i < polys.size(); ++i)
      set.polygons.push_back(
          json_points(polys[i], source + ": polygons[" + std::to_string(i) + "]"));
  }
  const auto& strokes = json_array(doc, "strokes", source);
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const auto& j = strokes[i];
    const std::string src = source + ": strokes[" + std::to_string(i) + "]";
    SkeletalStroke s;
    s.id = json_int(j, "id", src);
    s.skeleton = json_points(json_array(j, "skeleton", src), src + ": skeleton");
    s.width = numbers_from(json_array(j, "width", src), src + ": width");
    if (s.skeleton.size() < 2) throw InputError(src + ": skeleton", "needs at least 2 points");
    if (s.width.size() != s.skeleton.size())
      throw InputError(src + ": width", "expected " + std::to_string(s.skeleton.size()) +
                                            " values (one per skeleton point) but got " +
                                            std::to_string(s.width.size()));
    if (j.contains("ink")) s.ink = numbers_from(j["ink"], src + ": ink");
    if (s.ink.size() != s.skeleton.size()) s.ink.assign(s.skeleton.size(), 0.0);
    if (j.contains("connection_points")) {
      for (const auto& c : j["connection_points"]) {
        if (!c.is_number_integer() || c.get<int>() < 0 || c.get<std::size_t>() >= s.skeleton.size())
          throw InputError(src + ": connection_points", "indices must lie in the skeleton");
        s.connection_points.push_back(c.get<int>());
      }
    }
    s.flow_path = bspline_from_json(
        j.contains("flow_path") ? j["flow_path"] : throw InputError(src + ": flow_path", "missing"),
        src + ": flow_path");
    if (j.contains("skeleton_path"))
      s.skeleton_path = bspline_from_json(j["skeleton_path"], src + ": skeleton_path");
    if (j.contains("flesh")) {
      const auto& f = j["flesh"];
      s.flesh.vertices =
          json_points(json_array(f, "vertices", src + ": flesh"), src + ": flesh: vertices");
      s.flesh.uv = json_points(json_array(f, "uv", src + ": flesh"), src + ": flesh: uv");
      s.flesh.skeletal =
          json_points(json_array(f, "skeletal", src + ": flesh"), src + ": flesh: skeletal");
      const auto n = static_cast<int>(s.flesh.vertices.size());
      if (s.flesh.uv.size() != s.flesh.vertices.size() ||
          s.flesh.skeletal.size() != s.flesh.vertices.size())
        throw InputError(src + ": flesh", "uv and skeletal need one entry per vertex");
      for (const auto& t : json_array(f, "triangles", src + ": flesh")) {
        if (!t.is_array() || t.size() != 3 ||
            !std::all_of(t.begin(), t.end(), [](const auto& v) { return v.is_number_integer(); }))
          throw InputError(src + ": flesh: triangles", "expected [a, b, c] (vertex indices)");
        const long long a = t[0].get<long long>(), b = t[1].get<long long>(),
                        c = t[2].get<long long>();
        for (long long k : {a, b, c})
          if (k < 0 || k >= n)
            throw InputError(src + ": flesh: triangles", "vertex index out of range");
        s.flesh.triangles.push_back(
            {static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
      }
    }
    s.length = j.contains("length") ? json_number(j, "length", src) : polyline_length(s.skeleton);
    if (j.contains("mean_width")) s.mean_width = json_number(j, "mean_width", src);
    if (j.contains("ink_density")) s.ink_density = json_number(j, "ink_density", src);
    if (j.contains("dry_brush_ratio")) s.dry_brush_ratio = json_number(j, "dry_brush_ratio", src);
    if (j.contains("oscillation")) {
      s.oscillation.frequency = json_number(j["oscillation"], "frequency", src + ": oscillation");
      s.oscillation.magnitude = json_number(j["oscillation"], "magnitude", src + ": oscillation");
      if (j["oscillation"].contains("waves"))
        s.oscillation.waves = json_number(j["oscillation"], "waves", src + ": oscillation");
    }
    if (j.contains("water")) {
      if (!j["water"].is_boolean()) throw InputError(src + ": water", "must be true or false");
      s.water = j["water"].get<bool>();
    }
    if (j.contains("net_arc")) {
      if (!j["net_arc"].is_boolean()) throw InputError(src + ": net_arc", "must be true or false");
      s.net_arc = j["net_arc"].get<bool>();
    }
    for (const auto& p : s.skeleton) {
      if (p.x < -0.5 || p.y < -0.5 || p.x > set.image_width - 0.5 || p.y > set.image_height - 0.5)
        throw InputError(src + ": skeleton", "point lies outside the " +
                                                 std::to_string(set.image_width) + "x" +
                                                 std::to_string(set.image_height) + " image");
    }
    set.strokes.push_back(std::move(s));
  }
  if (doc.contains("obstacles")) {
    const auto& obs = json_array(doc, "obstacles", source);
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const std::string src = source + ": obstacles[" + std::to_string(i) + "]";
      InkMass m;
      m.id = json_int(obs[i], "id", src);
      m.outline = json_points(json_array(obs[i], "outline", src), src + ": outline");
      if (obs[i].contains("area")) m.area = json_number(obs[i], "area", src);
      if (obs[i].contains("max_width")) m.max_width = json_number(obs[i], "max_width", src);
      set.obstacles.push_back(std::move(m));
    }
  }
  if (doc.contains("params")) set.params = doc["params"];
  return set;
}

StrokeSet read_strokes_file(const std::string& path) {
  return strokes_from_json(read_json_file(path), path);
}

void write_strokes_file(const std::string& path, const StrokeSet& set) {
  write_json_file(path, strokes_to_json(set), -1);
}

}  // namespace inkflow
