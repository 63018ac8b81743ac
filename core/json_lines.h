// Where each value of a JSON text is: line numbers by JSON pointer, so errors
// in hand-edited files (project files) can name the key and its line.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace inkflow {

/// Line (1-based) where each value starts, keyed by JSON pointer ("" for the
/// root, "/field/grid", "/regions/0"). text must be valid JSON.
std::map<std::string, int> json_value_lines(const std::string& text);

/// A parsed JSON file with the line of every value, for messages of the form
/// "<file>: line N: <key>: <problem>".
struct JsonDocument {
  std::string path;
  nlohmann::json value;
  std::map<std::string, int> lines;

  /// Line of the value at pointer (or of its nearest ancestor that has one).
  int line_of(const std::string& pointer) const;
  /// "path: line N: pointer" for InputError's input field.
  std::string where(const std::string& pointer) const;
};

/// Reads and parses a JSON file (InputError naming the path, line and column
/// on a syntax error) and records its value lines.
JsonDocument read_json_document(const std::string& path);

/// Checks that value has only keys that the schema (a JSON value of the same
/// shape, e.g. an options struct's to_json()) has, with the same JSON types
/// (numbers match numbers; arrays are checked by element type against the
/// schema's first element), recursively. Throws InputError at doc.where(key)
/// naming the unknown key or the expected and found type.
void check_against_schema(const JsonDocument& doc, const std::string& pointer,
                          const nlohmann::json& value, const nlohmann::json& schema);

}  // namespace inkflow
