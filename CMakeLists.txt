cmake_minimum_required(VERSION 3.25)
project(sky VERSION 0.2.0 LANGUAGES C CXX)

# Real-time sky and cloud engine (sky::engine) and its double-precision CPU reference (sky::ref).
option(SKY_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(SKY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKY_BUILD_GL "Build the OpenGL engine, sky-render and sky-demo" ON)
# The sanitizer build (tests/run.sh, clang): AddressSanitizer + UndefinedBehaviorSanitizer with
# float-cast-overflow (which GCC's -fsanitize=undefined leaves out); SKY_FUZZ adds the libFuzzer
# harnesses of tests/fuzz and coverage instrumentation for them.
option(SKY_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow (clang)" OFF)
option(SKY_FUZZ "Build the libFuzzer harnesses (tests/fuzz; needs clang and SKY_SANITIZE)" OFF)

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

if(SKY_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKY_SANITIZE needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  set(SKY_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  if(SKY_FUZZ)
    list(APPEND SKY_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${SKY_SANITIZER_FLAGS})
  add_link_options(${SKY_SANITIZER_FLAGS})
elseif(SKY_FUZZ)
  message(FATAL_ERROR "SKY_FUZZ needs SKY_SANITIZE=ON")
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(glm REQUIRED)

add_subdirectory(luts)
if(SKY_BUILD_GL)
  add_subdirectory(engine)
  add_subdirectory(demo)
elseif(SKY_FUZZ)
  # sky-render's flag table is GL-free: the flag fuzzer of the GL-free sanitizer build parses it.
  add_library(sky_render_flags STATIC demo/src/render_flags.cpp)
  target_include_directories(sky_render_flags PUBLIC demo/src)
  target_link_libraries(sky_render_flags PUBLIC sky_cli sky_model PRIVATE sky_warnings)
endif()

# The package: `cmake --install build --prefix P`, then find_package(sky 0.2 CONFIG REQUIRED)
# with sky_DIR=P/lib/cmake/sky (or P on CMAKE_PREFIX_PATH). Relocatable: no path of the source
# or build tree is in it (tests/install checks that).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SKY_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/sky)
set(SKY_INSTALL_SHADERDIR ${CMAKE_INSTALL_DATADIR}/sky/shaders)
set(SKY_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/sky/data)
set(SKY_INSTALL_ATMOSPHEREDIR ${CMAKE_INSTALL_DATADIR}/sky/atmospheres)
set(SKY_INSTALLED_TARGETS sky_model sky_ref sky-ref)
if(SKY_BUILD_GL)
  list(APPEND SKY_INSTALLED_TARGETS sky_engine sky_glad sky-render sky-demo)
  install(DIRECTORY engine/include/sky DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # shaders/model is a link to the model's GLSL, installed as files below.
  install(DIRECTORY shaders/ DESTINATION ${SKY_INSTALL_SHADERDIR} PATTERN "model" EXCLUDE)
endif()
install(DIRECTORY luts/model/include/sky DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY luts/reference/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sky/reference FILES_MATCHING PATTERN "*.h")
install(DIRECTORY luts/model/include/sky/model/ DESTINATION ${SKY_INSTALL_SHADERDIR}/model FILES_MATCHING PATTERN "*.glsl")
install(DIRECTORY luts/data/ DESTINATION ${SKY_INSTALL_DATADIR})
install(DIRECTORY luts/atmospheres/ DESTINATION ${SKY_INSTALL_ATMOSPHEREDIR})
install(TARGETS ${SKY_INSTALLED_TARGETS} EXPORT skyTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT skyTargets NAMESPACE sky:: DESTINATION ${SKY_INSTALL_CMAKEDIR})
configure_package_config_file(engine/cmake/skyConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/skyConfig.cmake
  INSTALL_DESTINATION ${SKY_INSTALL_CMAKEDIR}
  PATH_VARS SKY_INSTALL_SHADERDIR SKY_INSTALL_DATADIR SKY_INSTALL_ATMOSPHEREDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skyConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skyConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/skyConfigVersion.cmake
  DESTINATION ${SKY_INSTALL_CMAKEDIR})
if(SKY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
