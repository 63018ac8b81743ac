# The pipelines: the stages composed into the jobs users run (animate, scene,
# shot, view). The commands, the tests and the bench all link this one library.

# The stroke cache's keys name the sources extraction is built from
# (extraction_cache.h): source_hash.cpp is rewritten when one of them changes.
file(GLOB_RECURSE inkflow_extraction_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
     ${PROJECT_SOURCE_DIR}/stroke_extraction/*.cpp ${PROJECT_SOURCE_DIR}/stroke_extraction/*.h)
# (and the pipeline's own stages kept in the cache: strokes_and_water)
list(APPEND inkflow_extraction_sources ${CMAKE_CURRENT_SOURCE_DIR}/animation_pipeline.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/extraction_cache.cpp)
list(SORT inkflow_extraction_sources)
set(inkflow_source_list ${CMAKE_CURRENT_BINARY_DIR}/extraction_sources.txt)
file(CONFIGURE OUTPUT ${inkflow_source_list} CONTENT "${inkflow_extraction_sources}")
set(inkflow_source_hash ${CMAKE_CURRENT_BINARY_DIR}/source_hash.cpp)
add_custom_command(
  OUTPUT ${inkflow_source_hash}
  COMMAND ${CMAKE_COMMAND} -DLIST=${inkflow_source_list} -DOUT=${inkflow_source_hash}
          "-DTAG=${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -P ${PROJECT_SOURCE_DIR}/cmake/source_hash.cmake
  DEPENDS ${inkflow_extraction_sources} ${inkflow_source_list}
          ${PROJECT_SOURCE_DIR}/cmake/source_hash.cmake
  COMMENT "Hashing the extraction's sources for the stroke cache")

inkflow_add_library(pipeline
  SOURCES animation_pipeline.cpp scan_scale.cpp frame_renderer.cpp scene_pipeline.cpp input_checks.cpp output_size.cpp camera_tour.cpp video_outputs.cpp transfer_pipeline.cpp paint_pipeline.cpp paint_animation.cpp edit_pipeline.cpp paint_edit_pipeline.cpp
          extraction_cache.cpp ${inkflow_source_hash}
  PUBLIC_DEPS inkflow::core inkflow::stroke_extraction inkflow::walkthrough
  PRIVATE_DEPS opencv_imgproc)
