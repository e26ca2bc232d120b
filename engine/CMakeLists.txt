# sky::engine: GL context backends, shader cache, frame planning and the render passes.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The GL loader is generated at build time from the Khronos XML bundled with python3-glad
# (--reproducible: no network), its symbols prefixed (cmake/prefix_glad.cmake). Every GL call
# in the engine goes through it; a host uses a loader of its own.
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --out-path ${GLAD_DIR} c
  COMMAND ${CMAKE_COMMAND} "-DFILES=${GLAD_DIR}/src/gl.c|${GLAD_DIR}/include/glad/gl.h"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/prefix_glad.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/prefix_glad.cmake
  COMMENT "Generating the glad2 GL 4.5 core loader" VERBATIM)
add_library(sky_glad STATIC ${GLAD_DIR}/src/gl.c)
set_target_properties(sky_glad PROPERTIES EXPORT_NAME glad)
target_include_directories(sky_glad PUBLIC $<BUILD_INTERFACE:${GLAD_DIR}/include>)

# The shaders are compiled into the library (gl/shader_files.h): an installed engine reads no
# source tree; RendererOptions::shader_dir or $SKY_SHADER_DIR override them for hot reload.
file(GLOB_RECURSE SKY_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp)
sky_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/engine_shaders.cpp FUNCTION sky::gl::embeddedShaders
  BASE ${PROJECT_SOURCE_DIR}/shaders FILES ${SKY_SHADER_FILES})

file(GLOB_RECURSE SKY_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sky_engine STATIC ${SKY_ENGINE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/engine_shaders.cpp)
add_library(sky::engine ALIAS sky_engine)
set_target_properties(sky_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(sky_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The glad loader is private: every GL call of the engine goes through it, none of the host's.
target_link_libraries(sky_engine
  PUBLIC sky_model glm::glm
  PRIVATE $<BUILD_INTERFACE:sky_warnings> sky_glad OpenGL::EGL PkgConfig::OSMESA OpenImageIO::OpenImageIO
          nlohmann_json::nlohmann_json)
