// strokes.json: the stroke model on disk (schema in docs/strokes_json.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/stroke.h"

namespace inkflow {

/// Serialises a stroke set (format "inkflow.strokes", version 1).
nlohmann::json strokes_to_json(const StrokeSet& set);
/// Parses and validates a stroke set; errors name source and the key.
StrokeSet strokes_from_json(const nlohmann::json& doc, const std::string& source);
/// Reads strokes.json from a file (InputError on any problem).
StrokeSet read_strokes_file(const std::string& path);
/// Writes strokes.json atomically.
void write_strokes_file(const std::string& path, const StrokeSet& set);

nlohmann::json bspline_to_json(const BSpline& s);
BSpline bspline_from_json(const nlohmann::json& v, const std::string& source);

}  // namespace inkflow
