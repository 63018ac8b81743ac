#include "core/json_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace inkflow {

int json_nesting_depth(const std::string& text, int* line_of_deepest) {
  int depth = 0, deepest = 0, line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) {
        deepest = depth;
        if (line_of_deepest) *line_of_deepest = line;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file does not exist");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // Hostile files (issue 18): every reader of a parsed document recurses,
  // so the nesting is bounded before anything parses it.
  int line = 0;
  if (json_nesting_depth(text, &line) > kMaxJsonDepth)
    throw InputError(path, "nests arrays and objects deeper than " + std::to_string(kMaxJsonDepth) +
                               " levels (at line " + std::to_string(line) + ")");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Translate the byte offset into a line and column.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(path, "invalid JSON at line " + std::to_string(line) + ", column " +
                               std::to_string(col) + ": " + what);
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double (issue 18: the library's text named no file).
    const std::string what = e.what();
    std::string token;
    const auto a = what.find('\''), b = what.rfind('\'');
    if (a != std::string::npos && b > a) token = what.substr(a + 1, b - a - 1);
    int line = 0;
    if (!token.empty())
      if (const auto at = text.find(token); at != std::string::npos)
        line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    throw InputError(path, (line ? "line " + std::to_string(line) + ": " : std::string()) +
                               "a number out of range" + (token.empty() ? "" : " (" + token + ")") +
                               ": numbers must be finite doubles");
  }
}

void write_json_file(const std::string& path, const nlohmann::json& value, int indent) {
  const std::string text = value.dump(indent) + "\n";
  write_atomically(path, [&](const std::string& tmp) { write_bytes_checked(tmp, text, path); });
}

namespace {
std::string type_name(const nlohmann::json& v) {
  return v.type_name();
}
const nlohmann::json& member(const nlohmann::json& obj, const std::string& key,
                             const std::string& source) {
  if (!obj.is_object()) throw InputError(source, "expected an object, found " + type_name(obj));
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(source + ": " + key, "missing");
  return *it;
}
}  // namespace

double json_number(const nlohmann::json& obj, const std::string& key, const std::string& source) {
  const auto& v = member(obj, key, source);
  if (!v.is_number())
    throw InputError(source + ": " + key, "expected a number, found " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(source + ": " + key, "is not finite");
  return d;
}

int json_int(const nlohmann::json& obj, const std::string& key, const std::string& source) {
  const auto& v = member(obj, key, source);
  if (!v.is_number_integer())
    throw InputError(source + ": " + key, "expected an integer, found " + type_name(v));
  return v.get<int>();
}

const nlohmann::json& json_array(const nlohmann::json& obj, const std::string& key,
                                 const std::string& source) {
  const auto& v = member(obj, key, source);
  if (!v.is_array())
    throw InputError(source + ": " + key, "expected an array, found " + type_name(v));
  return v;
}

Polyline json_points(const nlohmann::json& value, const std::string& source) {
  if (!value.is_array())
    throw InputError(source, "expected an array of [x, y] points, found " + type_name(value));
  Polyline pts;
  pts.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto& p = value[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(source + "[" + std::to_string(i) + "]", "expected [x, y] with two numbers");
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(source + "[" + std::to_string(i) + "]", "coordinates are not finite");
    pts.push_back({x, y});
  }
  return pts;
}

nlohmann::json points_to_json(const Polyline& points) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : points) {
    a.push_back({std::round(p.x * 1000.0) / 1000.0, std::round(p.y * 1000.0) / 1000.0});
  }
  return a;
}

}  // namespace inkflow
