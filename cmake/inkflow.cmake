# Shared helpers: every inkflow target gets the same standard, warnings and alias.

function(inkflow_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(INKFLOW_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# inkflow_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates target inkflow_<name> with alias inkflow::<name>; headers are included
# as "<folder>/<header>.h" from the repository root.
function(inkflow_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(inkflow_${name} STATIC ${ARG_SOURCES})
  add_library(inkflow::${name} ALIAS inkflow_${name})
  target_include_directories(inkflow_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(inkflow_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  inkflow_target_defaults(inkflow_${name})
endfunction()

# inkflow_add_test(<name> SOURCES ... DEPS ...): one GoogleTest executable,
# its tests discovered by ctest.
function(inkflow_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  inkflow_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
