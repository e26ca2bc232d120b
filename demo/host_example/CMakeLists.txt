# A host of the installed engine package, built on its own:
#   cmake -S demo/host_example -B build-host -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-host && build-host/sky-host-example --out frame.png
# It owns its GL context (EGL, surfaceless), its loader, its meshes, camera and targets; the
# engine lights its meshes and composites sky, clouds and aerial perspective into its colour.
cmake_minimum_required(VERSION 3.25)
project(sky_host_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sky 0.2 CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The host's own GL loader (the engine's is private to it).
set(HOST_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${HOST_GLAD_DIR}/src/gl.c ${HOST_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --out-path ${HOST_GLAD_DIR} c
  COMMENT "Generating the host's glad2 GL 4.5 core loader")
add_library(host_glad STATIC ${HOST_GLAD_DIR}/src/gl.c)
target_include_directories(host_glad PUBLIC ${HOST_GLAD_DIR}/include)

add_executable(sky-host-example main.cpp)
target_link_libraries(sky-host-example PRIVATE sky::engine host_glad OpenGL::EGL)
install(TARGETS sky-host-example RUNTIME DESTINATION bin)
