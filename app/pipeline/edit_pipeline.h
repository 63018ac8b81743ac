// The interactive editor's model for a project file (issue 17): the same
// strokes, water identification and field the `animate` pipeline builds
// (strokes_and_water, build_field), behind core's EditSession, so the
// editor shows the field `inkflow animate` will use.
#pragma once

#include <memory>
#include <string>

#include "core/edit_session.h"
#include "core/progress.h"
#include "core/project.h"
#include "walkthrough/flow_editor.h"
#include "walkthrough/transfer_editor.h"

namespace inkflow::pipeline {

/// An edit session of the project read from path: its painting, strokes
/// extracted inside its regions (or its cached strokes file), water
/// identified as `animate` identifies it. Throws InputError naming the
/// project for a bad painting, regions or strokes file.
std::unique_ptr<EditSession> open_edit_session(const Project& project, const std::string& path,
                                               ProgressSink& progress);

/// The editor's "play": the project's water animated by the animate pipeline
/// (prepare_animation with loop_frames, seed and fps), as the viewer shows it.
std::shared_ptr<const AnimatedWater> editor_animation(const Project& project,
                                                      const std::string& path, int loop_frames,
                                                      std::uint64_t seed, double fps);

/// The transfer editor's inputs: every group of the source project as a
/// tile (source_tiles), the target painting, a preview that places and
/// blends them as `inkflow transfer` does (placements_for, transfer_groups)
/// and a write that runs `inkflow transfer`'s job (run_transfer) into out.
TransferEditInputs transfer_edit_inputs(const std::string& source_project,
                                        const std::string& target, const std::string& out,
                                        ProgressSink& progress);

}  // namespace inkflow::pipeline
