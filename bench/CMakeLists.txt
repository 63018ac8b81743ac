find_package(benchmark REQUIRED)
add_executable(inkflow_bench extract_bench.cpp field_bench.cpp animate_bench.cpp)
target_link_libraries(inkflow_bench PRIVATE inkflow::stroke_extraction inkflow::walkthrough benchmark::benchmark)
inkflow_target_defaults(inkflow_bench)
