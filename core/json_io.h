// Reading and writing JSON files with errors that name the file, the key and the line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// Parses a JSON file. Throws InputError naming the path for a missing file and
/// naming the line and column for a syntax error.
nlohmann::json read_json_file(const std::string& path);

/// The deepest nesting of arrays and objects in JSON text (strings skipped);
/// line_of_deepest (optional) gets the line where it is first reached.
int json_nesting_depth(const std::string& text, int* line_of_deepest = nullptr);

/// The deepest nesting read_json_file accepts (projects nest about 6 deep).
inline constexpr int kMaxJsonDepth = 64;

/// Writes JSON (indented) to path atomically: temp file, then rename.
/// Throws InputError when the path cannot be written.
void write_json_file(const std::string& path, const nlohmann::json& value, int indent = 1);

/// Typed access that throws InputError("<source>: <key>", "expected …, found …").
/// source names the file (and parent keys) for the message.
double json_number(const nlohmann::json& obj, const std::string& key, const std::string& source);
int json_int(const nlohmann::json& obj, const std::string& key, const std::string& source);
const nlohmann::json& json_array(const nlohmann::json& obj, const std::string& key,
                                 const std::string& source);
/// [[x, y], ...] → points; each must be a pair of finite numbers.
Polyline json_points(const nlohmann::json& value, const std::string& source);
nlohmann::json points_to_json(const Polyline& points);

}  // namespace inkflow
