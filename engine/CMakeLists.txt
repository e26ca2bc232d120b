# sky::engine: GL context backends, shader cache, frame planning and the render passes.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The GL loader is generated at build time from the Khronos XML bundled with python3-glad
# (--reproducible: no network). Every GL call in the engine goes through it.
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --out-path ${GLAD_DIR} c
  COMMENT "Generating the glad2 GL 4.5 core loader")
add_library(sky_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(sky_glad PUBLIC ${GLAD_DIR}/include)

# The scene format (sky/scene.h: types, validation, JSON files) has no GL, so the CPU reference's
# tools read the same scene files through the same code.
add_library(sky_scene STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/scene.cpp)
add_library(sky::scene ALIAS sky_scene)
target_include_directories(sky_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sky_scene PRIVATE sky_warnings nlohmann_json::nlohmann_json)

file(GLOB_RECURSE SKY_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER SKY_ENGINE_SOURCES EXCLUDE REGEX "/src/scene/scene\\.cpp$")
add_library(sky_engine STATIC ${SKY_ENGINE_SOURCES})
add_library(sky::engine ALIAS sky_engine)
target_include_directories(sky_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sky_engine
  PUBLIC sky_scene sky_glad glm::glm
  PRIVATE sky_warnings sky_ref OpenGL::EGL PkgConfig::OSMESA OpenImageIO::OpenImageIO
          nlohmann_json::nlohmann_json)
target_compile_definitions(sky_engine PRIVATE SKY_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
