add_subdirectory(pipeline)

# Command-line text to values (the only argv parsing), shared with the tests.
inkflow_add_library(cli
  SOURCES cli_parsing.cpp stderr_progress.cpp
  PUBLIC_DEPS inkflow::core opencv_core)

add_executable(inkflow main.cpp commands_synth.cpp commands_extract.cpp commands_field.cpp commands_init.cpp commands_groups.cpp commands_animate.cpp commands_scene.cpp commands_shot.cpp commands_view.cpp commands_tour.cpp commands_web.cpp commands_transfer.cpp commands_paint.cpp)
target_link_libraries(inkflow PRIVATE inkflow::pipeline inkflow::cli inkflow::core inkflow::stroke_extraction inkflow::walkthrough
                                      opencv_imgproc opencv_imgcodecs CLI11::CLI11)
target_compile_definitions(inkflow PRIVATE INKFLOW_VERSION="${PROJECT_VERSION}"
  # The web exhibit's page and three.js (npm, pinned by tools/web_viewer/package-lock.json).
  INKFLOW_WEB_DIR="${PROJECT_SOURCE_DIR}/app/web"
  INKFLOW_THREE_DIR="${PROJECT_SOURCE_DIR}/tools/web_viewer/node_modules/three")
inkflow_target_defaults(inkflow)
