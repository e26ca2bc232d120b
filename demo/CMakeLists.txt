find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# sky-render's flag table and its scene, GL-free (the flag fuzzer in tests/fuzz links it too);
# the parser is the tools' shared one (sky_cli, luts/tools/cli).
add_library(sky_render_flags STATIC src/render_flags.cpp)
target_include_directories(sky_render_flags PUBLIC src)
target_link_libraries(sky_render_flags PUBLIC sky_cli sky_model PRIVATE sky_warnings)

add_executable(sky-render src/sky_render.cpp)
target_link_libraries(sky-render PRIVATE sky::engine sky_render_flags sky_cli sky_warnings nlohmann_json::nlohmann_json)

# sky-demo is a host like any other: its own GL calls (the window screenshot) go through a
# loader of its own, not the engine's.
set(SKY_DEMO_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${SKY_DEMO_GLAD_DIR}/src/gl.c ${SKY_DEMO_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --out-path ${SKY_DEMO_GLAD_DIR} c
  COMMENT "Generating sky-demo's glad2 GL 4.5 core loader")
add_library(sky_demo_glad STATIC ${SKY_DEMO_GLAD_DIR}/src/gl.c)
target_include_directories(sky_demo_glad PUBLIC ${SKY_DEMO_GLAD_DIR}/include)

add_executable(sky-demo src/sky_demo.cpp)
target_link_libraries(sky-demo PRIVATE sky::engine sky_demo_glad sky_cli sky_warnings glfw PkgConfig::IMGUI
  ${CMAKE_DL_LIBS})
