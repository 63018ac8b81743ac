// Flow fields on disk: float32 OpenEXR (OpenImageIO) with channels R = u and
// G = v in painting pixels per frame (x right, y down), one EXR pixel per grid
// cell, covering exactly the region rectangle (cell centres spread evenly over
// it). The region and the parameters that built the field are metadata.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/field/flow_grid.h"

namespace inkflow {

/// Writes atomically (no partial file on failure). Metadata: "inkflow:region"
/// = "x,y,w,h", "inkflow:units" = "painting pixels per frame",
/// "inkflow:params" = params as JSON text. Throws InputError naming path.
void write_field_exr(const std::string& path, const FlowGrid& field,
                     const nlohmann::json& params = nlohmann::json::object());

struct FieldFile {
  FlowGrid field;
  nlohmann::json params;  ///< the "inkflow:params" metadata (empty object if absent)
};

/// Reads a field written by write_field_exr (or any 2+ channel float EXR; the
/// region defaults to the image rectangle at the origin). Throws InputError
/// naming path for a missing or corrupt file.
FieldFile read_field_exr(const std::string& path);

}  // namespace inkflow
