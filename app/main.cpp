// inkflow: brings scanned Chinese ink paintings of water to life.
// The only place that parses argv, prints results and chooses exit codes:
// 0 success, 1 processing failure, 2 bad usage or bad input.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage_cache.h"

int main(int argc, char** argv) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  CLI::App app{
      "inkflow: finds the strokes that draw the water in a scanned ink painting,\n"
      "builds a flow field from them and animates them."};
  app.set_version_flag("--version", std::string("inkflow ") + INKFLOW_VERSION);
  app.require_subcommand(1);
  bool no_cache = false;
  app.add_flag("--no-cache", no_cache,
               "recompute every stage (the cache of backgrounds and outlines is off; also "
               "INKFLOW_CACHE=off; its folder: INKFLOW_CACHE_DIR, else ~/.cache/inkflow)");
  std::map<CLI::App*, inkflow::app::Command> commands;
  auto add = [&](auto fn) {
    const std::size_t before = app.get_subcommands({}).size();
    auto cmd = fn(app);
    commands[app.get_subcommands({})[before]] = cmd;
  };
  add(inkflow::app::add_synth_command);
  add(inkflow::app::add_extract_command);
  add(inkflow::app::add_field_command);
  add(inkflow::app::add_init_command);
  add(inkflow::app::add_groups_command);
  add(inkflow::app::add_transfer_command);
  add(inkflow::app::add_paint_command);
  add(inkflow::app::add_animate_command);
  add(inkflow::app::add_scene_command);
  add(inkflow::app::add_shot_command);
  add(inkflow::app::add_view_command);
  add(inkflow::app::add_tour_command);
  add(inkflow::app::add_web_command);
  // An unknown command is named (CLI11 would only say that one is required).
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] == '-') continue;
    bool known = false;
    std::string names;
    for (const auto* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == arg;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "inkflow: unknown command '" << arg << "' (the commands: " << names
                << ")\n(run 'inkflow --help')\n";
      return 2;
    }
    break;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "inkflow: " << e.what()
              << "\n(run 'inkflow --help' or 'inkflow <command> --help')\n";
    return 2;
  }
  if (!no_cache) inkflow::stage_cache().enable(inkflow::default_cache_folder());
  try {
    for (auto* sub : app.get_subcommands()) return commands.at(sub)();
  } catch (const inkflow::InputError& e) {
    std::cerr << "inkflow: error: " << inkflow::with_output_names(e.what()) << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "inkflow: error: bad JSON value: " << e.what() << "\n";
    return 2;
  } catch (const inkflow::ProcessingError& e) {
    std::cerr << "inkflow: failed: " << inkflow::with_output_names(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "inkflow: failed: " << inkflow::with_output_names(e.what()) << "\n";
    return 1;
  }
  return 2;
}
