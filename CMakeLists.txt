cmake_minimum_required(VERSION 3.25)
project(inkflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(INKFLOW_WERROR "Treat warnings as errors (CI)" OFF)
option(INKFLOW_BUILD_TESTS "Build the GoogleTest suites" ON)
option(INKFLOW_BUILD_BENCH "Build the Google Benchmark suites" ON)
# Issue 18: the test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (scripts/test runs it in build-asan; see tests/sanitizer/).
# AddressSanitizer checks every memory access (null and wild pointers, bounds,
# use after free, leaks); UBSan adds what ASan cannot see: signed overflow,
# shifts, division by zero, array bounds, float-to-int overflow, bool/enum values,
# unreachable and missing returns. UBSan's null, object-size, alignment,
# pointer-overflow, nonnull and vptr checks are left to ASan (or, for vptr,
# unused): they instrument every dereference, which doubled the compile time
# of the Eigen and JSON code (the sanitized build must fit the CI budget).
option(INKFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(INKFLOW_SANITIZE)
  set(INKFLOW_SANITIZERS
      -fsanitize=address,undefined,float-cast-overflow
      -fno-sanitize=null,nonnull-attribute,returns-nonnull-attribute,object-size,alignment,pointer-overflow,vptr)
  add_compile_options(${INKFLOW_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(${INKFLOW_SANITIZERS})
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo video videoio ximgproc)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Video in and out (issue 13): FFmpeg's libraries.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

include(cmake/inkflow.cmake)

add_subdirectory(core)
add_subdirectory(stroke_extraction)
add_subdirectory(walkthrough)
add_subdirectory(app)

if(INKFLOW_BUILD_TESTS OR INKFLOW_BUILD_BENCH)
  add_subdirectory(tests/fixtures)
endif()
if(INKFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INKFLOW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
