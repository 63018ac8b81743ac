# Test files keep their helpers in anonymous namespaces under common names: never
# merged into unity sources (the sanitized build merges the libraries' sources).
set(CMAKE_UNITY_BUILD OFF)
include(GoogleTest)
find_package(GTest REQUIRED)

inkflow_add_test(core_tests
  SOURCES core/geometry_test.cpp core/bspline_test.cpp core/stroke_io_test.cpp core/synthetic_painting_test.cpp
          core/atomic_file_test.cpp core/image_io_test.cpp core/stage_cache_test.cpp core/object_outline_test.cpp core/random_stream_test.cpp core/options_schema_test.cpp core/field/stable_fluids_test.cpp core/field/field_stages_test.cpp core/project_test.cpp core/project_edit_test.cpp
          core/animation/pattern_groups_test.cpp core/animation/ink_fading_test.cpp
          core/animation/stroke_timeline_test.cpp core/animation/boat_wake_test.cpp
          core/animation/texture_flow_test.cpp core/transfer/poisson_blend_test.cpp core/transfer/stroke_transform_test.cpp core/transfer/group_fill_test.cpp core/transfer/group_transfer_test.cpp
          core/field/painterly_fields_test.cpp core/field/horn_schunck_test.cpp core/painterly/brush_strokes_test.cpp core/painterly/paint_regions_test.cpp core/painterly/density_control_test.cpp core/painterly/stroke_animation_test.cpp
  DEPS inkflow::core opencv_imgproc opencv_imgcodecs opencv_photo opencv_video OpenImageIO::OpenImageIO Eigen3::Eigen
  SHARDS 4 COST 30)

# The hand-labelled real set (tests/data/real): a development tool that scores
# extraction and water identification on it.
add_library(inkflow_real_set STATIC real/real_set.cpp)
target_include_directories(inkflow_real_set PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(inkflow_real_set PUBLIC INKFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(inkflow_real_set PUBLIC inkflow::stroke_extraction opencv_imgproc)
inkflow_target_defaults(inkflow_real_set)
inkflow_add_test(stroke_extraction_tests
  SOURCES stroke_extraction/extraction_scoring.cpp stroke_extraction/extract_strokes_test.cpp
          stroke_extraction/skeleton_graph_test.cpp stroke_extraction/skeletal_stroke_fit_test.cpp
          stroke_extraction/ink_density_test.cpp stroke_extraction/wash_stroke_test.cpp
          stroke_extraction/field_scoring.cpp stroke_extraction/field_from_strokes_test.cpp
          stroke_extraction/project_sample_test.cpp stroke_extraction/water_strokes_test.cpp
          stroke_extraction/stroke_splitting_test.cpp
  DEPS inkflow::stroke_extraction inkflow_real_set opencv_imgproc
  SHARDS 4 COST 30)

inkflow_add_test(walkthrough_tests
  SOURCES walkthrough/headless_gl_test.cpp walkthrough/stroke_renderer_test.cpp walkthrough/object_mesh_test.cpp
          walkthrough/gltf_export_test.cpp walkthrough/gltf_import_test.cpp walkthrough/scene_builder_test.cpp
          walkthrough/screen_picking_test.cpp walkthrough/viewer_test.cpp walkthrough/camera_controller_test.cpp
  DEPS inkflow::walkthrough OpenGL::OpenGL opencv_imgproc TinyGLTF::TinyGLTF glfw
  SHARDS 2 COST 10)
# The viewer's window tests need a display: a virtual one where xvfb-run exists.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME walkthrough.viewer_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 800x600x24" $<TARGET_FILE:walkthrough_tests>
                   --gtest_filter=Viewer.*)
  set_tests_properties(walkthrough.viewer_xvfb PROPERTIES TIMEOUT 120)
endif()

# The command line, run as a user would: exit codes, messages, no partial output.
# In three parts that run side by side (one took 255 s under the sanitizers, near its timeout).
foreach(part 1 2 3)
  add_test(NAME cli.bad_input_${part} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh
           $<TARGET_FILE:inkflow> ${PROJECT_SOURCE_DIR} ${part})
  set_tests_properties(cli.bad_input_${part} PROPERTIES TIMEOUT 300 COST 90)
endforeach()

# Formatting: every C++ file matches the committed .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${CLANG_FORMAT}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# Development tool (not a test): score a strokes.json against a synth truth.
add_executable(extraction_score stroke_extraction/score_tool.cpp stroke_extraction/extraction_scoring.cpp)
target_link_libraries(extraction_score PRIVATE inkflow::core)
add_executable(field_score stroke_extraction/field_score_tool.cpp stroke_extraction/field_scoring.cpp)
target_link_libraries(field_score PRIVATE inkflow::core)

# Development tool (not a test): decode a video and compare it with its PNG frames.
add_executable(video_score app/video_score_tool.cpp)
target_link_libraries(video_score PRIVATE inkflow::core opencv_imgproc)

# The whole pipeline as the app runs it (extraction + field + animation + GL renderer).
inkflow_add_test(app_tests
  SOURCES app/animate_test.cpp app/shot_test.cpp app/boat_test.cpp app/real_paintings_test.cpp
          app/extraction_cache_test.cpp app/cli_parsing_test.cpp app/options_doc_test.cpp app/video_test.cpp app/tour_test.cpp app/transfer_test.cpp app/paint_test.cpp app/paint_animation_test.cpp app/edit_test.cpp app/paint_edit_test.cpp
          stroke_extraction/extraction_scoring.cpp
  DEPS inkflow::pipeline inkflow::cli inkflow_test_projects inkflow_real_set opencv_imgproc opencv_video opencv_imgcodecs opencv_photo
  COST 20)

# glTF: the Khronos validator (npm, tools/gltf_validator) must report 0 errors, 0 warnings.
add_executable(write_test_glb walkthrough/write_test_glb.cpp)
target_link_libraries(write_test_glb PRIVATE inkflow::walkthrough opencv_imgproc)
find_program(NODE node)
if(NODE)
  add_test(NAME gltf.validator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough/validate_glb.sh
           $<TARGET_FILE:write_test_glb> ${PROJECT_SOURCE_DIR})
  add_test(NAME gltf.sample_glb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough/validate_sample_glb.sh
           $<TARGET_FILE:inkflow> ${PROJECT_SOURCE_DIR})
  set_tests_properties(gltf.sample_glb PROPERTIES TIMEOUT 300)
endif()

# The web exhibit in headless Chromium (issue 13).
add_executable(image_compare app/image_compare_tool.cpp)
target_link_libraries(image_compare PRIVATE inkflow::core opencv_imgproc)
if(NODE)
  add_test(NAME web.exhibit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/web_test.sh $<TARGET_FILE:inkflow>
           $<TARGET_FILE:image_compare> ${PROJECT_SOURCE_DIR})
  set_tests_properties(web.exhibit PROPERTIES TIMEOUT 300 COST 50)
endif()

add_executable(real_score real/real_score_tool.cpp)
target_link_libraries(real_score PRIVATE inkflow_real_set opencv_imgcodecs)

# Issue 18: a bounded mutation fuzzer per parser (project, strokes, polygons,
# scribbles, GLB import) over the committed corpus; each test runs 20 s.
# Longer runs: inkflow_fuzz TARGET --corpus tests/fuzz/corpus/TARGET --seconds 600.
add_executable(inkflow_fuzz fuzz/fuzz_parsers.cpp)
target_link_libraries(inkflow_fuzz PRIVATE inkflow::pipeline)
foreach(target project strokes polygons scribbles glb)
  add_test(NAME fuzz.${target}
           COMMAND inkflow_fuzz ${target} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
                   --seconds 20 --seed 1 --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_findings)
  set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT 120 COST 21)
endforeach()
