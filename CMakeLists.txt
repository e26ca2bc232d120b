cmake_minimum_required(VERSION 3.25)
project(sky VERSION 0.1.0 LANGUAGES C CXX)

# Real-time sky and cloud engine (sky::engine) and its double-precision CPU reference (sky::ref).
option(SKY_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(SKY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKY_BUILD_GL "Build the OpenGL engine, sky-render and sky-demo" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One place for the warning policy; every target links sky_warnings.
add_library(sky_warnings INTERFACE)
target_compile_options(sky_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${SKY_WERROR}>:-Werror>)
# GCC 12 at -O3 reports std::string concatenation as overlapping memcpy (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sky_warnings INTERFACE -Wno-restrict)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(glm REQUIRED)

add_subdirectory(luts)
if(SKY_BUILD_GL)
  add_subdirectory(engine)
  add_subdirectory(demo)
endif()
if(SKY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
