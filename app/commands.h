// The inkflow subcommands. Each registers its options on the CLI11 app and
// returns the function that runs it (exit status 0 on success).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace inkflow::app {

using Command = std::function<int()>;

Command add_synth_command(CLI::App& app);
Command add_extract_command(CLI::App& app);
Command add_field_command(CLI::App& app);
Command add_init_command(CLI::App& app);
Command add_groups_command(CLI::App& app);
Command add_animate_command(CLI::App& app);
Command add_scene_command(CLI::App& app);
Command add_shot_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_tour_command(CLI::App& app);
Command add_web_command(CLI::App& app);
Command add_transfer_command(CLI::App& app);
Command add_paint_command(CLI::App& app);

}  // namespace inkflow::app
