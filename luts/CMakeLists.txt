# sky::model: the GL-free, solver-free model layer (atmosphere, scene, cloud and quality
# descriptions with their validation, spectral tables, colour matching, units, and the GLSL files
# both languages compile). Its data tables and preset atmospheres are compiled in.
include(model/cmake/embed_files.cmake)
file(GLOB SKY_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/src/*.cpp)
file(GLOB SKY_MODEL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/data/*.csv ${CMAKE_CURRENT_SOURCE_DIR}/atmospheres/*.json)
sky_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/model_files.cpp FUNCTION sky::model::embeddedModelFiles
  BASE ${CMAKE_CURRENT_SOURCE_DIR} FILES ${SKY_MODEL_FILES})
# The GLSL both languages compile sits beside its C++ header (sky/model/lut_mapping.h includes
# it); shaders include it as "../model/<file>" through the link shaders/model -> here, which the
# engine's compiled-in copy resolves to "model/<file>".
file(GLOB SKY_MODEL_GLSL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/include/sky/model/*.glsl)
sky_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/model_shaders.cpp FUNCTION sky::model::embeddedModelShaders
  BASE ${CMAKE_CURRENT_SOURCE_DIR}/model/include/sky FILES ${SKY_MODEL_GLSL})
add_library(sky_model STATIC ${SKY_MODEL_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/model_files.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/model_shaders.cpp)
add_library(sky::model ALIAS sky_model)
set_target_properties(sky_model PROPERTIES EXPORT_NAME model OUTPUT_NAME sky_model)
target_include_directories(sky_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/model/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(sky_model PUBLIC nlohmann_json::nlohmann_json glm::glm PRIVATE $<BUILD_INTERFACE:sky_warnings>)

# sky::ref: the double-precision CPU reference (media, phase functions, estimators) and the
# sky-ref tool. Depends on the model, never on the engine.
file(GLOB SKY_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(sky_ref STATIC ${SKY_REF_SOURCES})
add_library(sky::ref ALIAS sky_ref)
set_target_properties(sky_ref PROPERTIES EXPORT_NAME ref OUTPUT_NAME sky_ref)
target_include_directories(sky_ref PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/sky>)
target_link_libraries(sky_ref PUBLIC sky_model Threads::Threads PRIVATE $<BUILD_INTERFACE:sky_warnings> OpenImageIO::OpenImageIO)

# sky_cli: the one command-line parser of every tool (sky-ref here, sky-render, sky-demo and
# sky-bench too), on CLI11 (Debian libcli11-dev); tools/cli/cli_flags.h states its rules.
find_package(CLI11 2 REQUIRED CONFIG)
add_library(sky_cli STATIC tools/cli/cli_flags.cpp)
target_include_directories(sky_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli)
target_link_libraries(sky_cli PUBLIC sky_model PRIVATE CLI11::CLI11 sky_warnings)

# sky-ref's subcommands (everything in tools/ but main.cpp) as a library, so the flag fuzzer
# (tests/fuzz) parses their real flag tables.
file(GLOB SKY_REF_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
list(REMOVE_ITEM SKY_REF_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/main.cpp)
add_library(sky_ref_tools STATIC ${SKY_REF_TOOL_SOURCES})
target_include_directories(sky_ref_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(sky_ref_tools PUBLIC sky_ref sky_cli PRIVATE sky_warnings)
add_executable(sky-ref tools/main.cpp)
target_link_libraries(sky-ref PRIVATE sky_ref_tools sky_warnings)
# sky-ref strategies: its default cloud scene and the gnuplot script of its plots, compiled in
# (an installed sky-ref reads no source tree).
sky_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/strategies_files.cpp FUNCTION sky::ref::embeddedStrategyFiles
  BASE ${PROJECT_SOURCE_DIR} FILES ${PROJECT_SOURCE_DIR}/demo/scenes/clouds.json
  ${PROJECT_SOURCE_DIR}/tests/bench/plot_strategies.gp)
target_sources(sky_ref_tools PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/strategies_files.cpp)
find_program(SKY_REF_GNUPLOT_EXECUTABLE gnuplot)
if(NOT SKY_REF_GNUPLOT_EXECUTABLE)
  set(SKY_REF_GNUPLOT_EXECUTABLE gnuplot)
endif()
target_compile_definitions(sky_ref_tools PRIVATE SKY_REF_GNUPLOT="${SKY_REF_GNUPLOT_EXECUTABLE}")
