# GL tests: one binary, run once per backend (one backend per process). The backend comes from
# SKY_TEST_BACKEND (egl, osmesa, or egl-device: EGL forced onto its device platform); any GL error
# during a test fails it. Property values here must not be lists: gtest_discover_tests splits
# them into separate arguments.
file(GLOB SKY_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The reference cache (SKY_REFERENCE_CACHE_DIR) comes with sky_test_reference (tests/support).
add_executable(sky_gl_tests ${SKY_GL_TESTS} gl_test_main.cpp)
target_include_directories(sky_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sky_gl_tests PRIVATE sky::engine sky_glad sky_ref sky_test_reference sky_test_extremes sky_warnings
  GTest::gtest)
target_compile_definitions(sky_gl_tests PRIVATE SKY_DEMO_SCENES_DIR="${PROJECT_SOURCE_DIR}/demo/scenes"
  SKY_COLOUR_REFERENCE="${PROJECT_SOURCE_DIR}/tests/data/sky_colour_reference.csv")
# Wall-time ratios (the reprojection's cost test) run alone: with ctest -j they would share the
# two cores with another llvmpipe process and measure the contention, not the passes.
set(SKY_GL_TIMED_TESTS "CloudReprojectionTest.OneInSixteenShadesTwelveTimesFewerAndRunsFourTimesFasterAt320x180")
# The soak of a few minutes per backend (tests/gl/soak_test.cpp; its short version runs by default);
# the extreme table's non-earth atmospheres (one reference precompute each).
set(SKY_GL_SLOW_TESTS "SoakTest.Long*:SceneMutationTest.All*:ExtremeTableTest.Slow*")
# The cloud passes' accuracy tests on OSMesa are slow-tier: every pass they cover (fragment and
# compute march, reprojection, shadow map, terrain, the lighting queries) is in the golden set,
# checked by default on both backends, and the two backends' goldens are bit-identical on this
# Mesa (docs/golden.md). The second run cost ~100 s of CI wall time (2026-12-18).
set(SKY_GL_OSMESA_SLOW_TESTS "CloudShadowTest.*:CloudReprojectionTest.*:CloudMarchTest.*:CloudMarchReferenceTest.*:LightingTest.*")
foreach(backend egl osmesa)
  set(backend_slow "${SKY_GL_SLOW_TESTS}")
  if(backend STREQUAL "osmesa")
    set(backend_slow "${SKY_GL_SLOW_TESTS}:${SKY_GL_OSMESA_SLOW_TESTS}")
  endif()
  gtest_discover_tests(sky_gl_tests TEST_PREFIX "${backend}." TEST_FILTER "-${SKY_GL_TIMED_TESTS}:${backend_slow}"
    PROPERTIES ENVIRONMENT "SKY_TEST_BACKEND=${backend}" LABELS "gl" FIXTURES_REQUIRED reference_cache
    DISCOVERY_TIMEOUT 60)
  if(backend STREQUAL "egl")  # on OSMesa the timed test is in the slow set above
    gtest_discover_tests(sky_gl_tests TEST_PREFIX "${backend}." TEST_FILTER "${SKY_GL_TIMED_TESTS}"
      PROPERTIES ENVIRONMENT "SKY_TEST_BACKEND=${backend}" LABELS "gl" RUN_SERIAL TRUE
      DISCOVERY_TIMEOUT 60)
  endif()
  gtest_discover_tests(sky_gl_tests TEST_PREFIX "${backend}." TEST_FILTER "${backend_slow}"
    PROPERTIES ENVIRONMENT "SKY_TEST_BACKEND=${backend}" LABELS "slow-gl" TIMEOUT 1800
    DISCOVERY_TIMEOUT 60 FIXTURES_REQUIRED reference_cache)
endforeach()

# The EGL device platform, the fallback when surfaceless is missing, forced on.
gtest_discover_tests(sky_gl_tests TEST_PREFIX "egl-device." TEST_FILTER "ContextTest.*:FloatTargetTest.*"
  PROPERTIES ENVIRONMENT "SKY_TEST_BACKEND=egl-device" LABELS "gl" DISCOVERY_TIMEOUT 60)

# Shader lint, part 1: glslangValidator on every stage file, as a bare `glslangValidator -l F`
# (includes resolved beside each file; the model's shared GLSL, luts/model/include/sky/model, is
# reached through the link shaders/model and included as "../model/...").
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
file(GLOB_RECURSE SKY_SHADER_STAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp)
foreach(stage ${SKY_SHADER_STAGES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/shaders ${stage})
  add_test(NAME "glslang.${rel}" COMMAND ${GLSLANG_VALIDATOR} -l ${stage})
  set_tests_properties("glslang.${rel}" PROPERTIES LABELS "lint")
endforeach()
