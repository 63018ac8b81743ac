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

# inkflow_add_test(<name> SOURCES ... DEPS ... [SHARDS <n>] [COST <c>]): one
# GoogleTest executable. Without SHARDS ctest discovers each of its tests. With
# SHARDS it runs as n ctest tests <name>.shard_<k> (GoogleTest's own sharding:
# the i-th test runs in shard i mod n), so a library of many small tests pays
# the executable's start-up (loading some 275 shared libraries: 0.5 s, 0.7 s
# under the sanitizers) n times, not once per test. COST: ctest -j starts the
# costlier tests first (until it has measured them), so on CI's two cores the
# long ones do not run last, one core idle.
function(inkflow_add_test name)
  cmake_parse_arguments(ARG "" "SHARDS;COST" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  inkflow_target_defaults(${name})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  if(ARG_SHARDS)
    math(EXPR last "${ARG_SHARDS} - 1")
    foreach(k RANGE ${last})
      add_test(NAME ${name}.shard_${k} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(${name}.shard_${k} PROPERTIES TIMEOUT 600 COST ${ARG_COST}
                           ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${k}")
    endforeach()
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${ARG_COST})
  endif()
endfunction()
