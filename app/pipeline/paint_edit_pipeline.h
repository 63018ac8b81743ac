// The painterly editor's model for a paint config (issue 17, "Painterly"):
// apart from edit_pipeline.h because the paint config's StrokeStyle and the
// synthetic painting's are two types of one name (no file includes both).
#pragma once

#include <string>

#include "walkthrough/paint_editor.h"

namespace inkflow::pipeline {

/// The painterly editor's inputs for a paint config (read from config_path)
/// and its image: the mean-shift segments, a render that runs `inkflow
/// paint` (paint_image), and a save that writes the config atomically (mask
/// paths relative to its folder again).
PaintEditInputs paint_edit_inputs(const std::string& config_path, const std::string& image);

}  // namespace inkflow::pipeline
