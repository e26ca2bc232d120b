# sky-bench: error against run time for every atmosphere quality knob (a benchmark, not a test;
# DESIGN.md section 8). Writes CSV, a gnuplot PNG and a Markdown table.
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found (Debian: gnuplot-nox): sky-bench will fail to write its plot")
  set(GNUPLOT_EXECUTABLE gnuplot)
endif()

add_executable(sky-bench sky_bench.cpp cloud_bench.cpp extremes_bench.cpp bench_io.cpp)
# engine/src for loadChannelAtmosphere: the reference must see the engine's channel atmosphere,
# exactly as the accuracy test does, so the two share one cached reference.
target_include_directories(sky-bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(sky-bench PRIVATE sky::engine sky_glad sky_ref sky_test_reference sky_test_extremes sky_cli sky_warnings)
target_compile_definitions(sky-bench PRIVATE
  SKY_BENCH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_atmosphere.gp"
  SKY_BENCH_CLOUD_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_clouds.gp"
  SKY_BENCH_CLOUD_OUT="${PROJECT_SOURCE_DIR}/docs/bench/clouds.csv"
  SKY_BENCH_GNUPLOT="${GNUPLOT_EXECUTABLE}"
  SKY_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKY_BENCH_DEFAULT_OUT="${PROJECT_SOURCE_DIR}/docs/bench/atmosphere.csv")

# Smoke test: a few rows, 2 frames, into the build tree; the CSV must have the header and >= 3
# rows and the plot must exist. The reference is cached in the build tree (shared with the
# accuracy test), so only the first run of either pays its precompute.
add_test(NAME bench.quick
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:sky-bench> -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/bench-quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick.cmake)
set_tests_properties(bench.quick PROPERTIES LABELS "bench" TIMEOUT 300 FIXTURES_REQUIRED reference_cache)

# The same for the cloud knobs (sky-bench --clouds --quick: 3 rows); the cloud reference image
# comes from the cache that reference.cache_fill renders.
add_test(NAME bench.clouds_quick
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:sky-bench> -DCLOUDS=1 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/bench-clouds-quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick.cmake)
set_tests_properties(bench.clouds_quick PROPERTIES LABELS "bench" TIMEOUT 600 FIXTURES_REQUIRED reference_cache)
