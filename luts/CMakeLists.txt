# sky::ref: the double-precision CPU reference (media, phase functions, estimators) and the
# sky-ref tool. No GL.
file(GLOB SKY_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(sky_ref STATIC ${SKY_REF_SOURCES})
add_library(sky::ref ALIAS sky_ref)
target_include_directories(sky_ref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sky_ref PUBLIC Threads::Threads nlohmann_json::nlohmann_json glm::glm
  PRIVATE sky_warnings OpenImageIO::OpenImageIO)
# The physical tables ship in the source tree and are installed beside the binaries.
target_compile_definitions(sky_ref PUBLIC SKY_REF_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SKY_REF_ATMOSPHERE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/atmospheres")

file(GLOB SKY_REF_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
add_executable(sky-ref ${SKY_REF_TOOL_SOURCES})
target_link_libraries(sky-ref PRIVATE sky_ref sky_scene sky_warnings)
# sky-ref strategies: its default cloud scene and the gnuplot script of its plots.
find_program(SKY_REF_GNUPLOT_EXECUTABLE gnuplot)
if(NOT SKY_REF_GNUPLOT_EXECUTABLE)
  set(SKY_REF_GNUPLOT_EXECUTABLE gnuplot)
endif()
target_compile_definitions(sky-ref PRIVATE SKY_REF_DEMO_CLOUD_SCENE="${PROJECT_SOURCE_DIR}/demo/scenes/clouds.json"
  SKY_REF_PLOT_STRATEGIES="${PROJECT_SOURCE_DIR}/tests/bench/plot_strategies.gp"
  SKY_REF_GNUPLOT="${SKY_REF_GNUPLOT_EXECUTABLE}")
