find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(sky_cli_args STATIC src/cli_args.cpp)
target_include_directories(sky_cli_args PUBLIC src)
target_link_libraries(sky_cli_args PRIVATE sky_warnings)

add_executable(sky-render src/sky_render.cpp)
target_link_libraries(sky-render PRIVATE sky::engine sky_cli_args sky_warnings nlohmann_json::nlohmann_json)

add_executable(sky-demo src/sky_demo.cpp)
target_link_libraries(sky-demo PRIVATE sky::engine sky_cli_args sky_warnings glfw PkgConfig::IMGUI
  ${CMAKE_DL_LIBS})
