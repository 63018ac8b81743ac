# Like the tests, never merged into unity sources.
set(CMAKE_UNITY_BUILD OFF)
find_package(benchmark REQUIRED)
add_executable(inkflow_bench extract_bench.cpp field_bench.cpp animate_bench.cpp transfer_bench.cpp paint_bench.cpp edit_bench.cpp)
target_link_libraries(inkflow_bench PRIVATE inkflow::pipeline inkflow_test_projects benchmark::benchmark opencv_photo)
target_compile_definitions(inkflow_bench PRIVATE INKFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inkflow_target_defaults(inkflow_bench)

# The labelled real set through the pipeline users run (needs the tests' real-set library).
if(TARGET inkflow_real_set)
  add_executable(inkflow_real_bench real_bench.cpp)
  target_link_libraries(inkflow_real_bench PRIVATE inkflow::pipeline inkflow_real_set benchmark::benchmark)
  target_compile_definitions(inkflow_real_bench PRIVATE INKFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  inkflow_target_defaults(inkflow_real_bench)
endif()
