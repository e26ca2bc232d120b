# The converged all-orders CPU reference, answered for a list of queries and cached on disk in the
# build tree: shared by the GL accuracy tests and sky-bench, so whichever runs first pays the ~35 s
# precompute and the other reads the cache (the key hashes atmosphere, solver options, queries).
add_library(sky_test_reference STATIC reference_cache.cpp reference_queries.cpp cloud_reference_cache.cpp
  extreme_table.cpp)
target_include_directories(sky_test_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sky_test_reference PUBLIC SKY_REFERENCE_CACHE_DIR="${CMAKE_BINARY_DIR}/reference-cache")
target_link_libraries(sky_test_reference PUBLIC sky_ref PRIVATE sky_warnings)

# One solver precompute for every query set, and every cloud reference image, before the tests
# that read them (FIXTURES_REQUIRED reference_cache), instead of one per test process.
add_executable(sky_reference_cache_fill reference_cache_fill.cpp)
target_link_libraries(sky_reference_cache_fill PRIVATE sky_test_reference sky_ref sky_warnings)
add_test(NAME reference.cache_fill COMMAND sky_reference_cache_fill)
set_tests_properties(reference.cache_fill PROPERTIES FIXTURES_SETUP reference_cache LABELS "reference" TIMEOUT 900)

# The extreme table (issue 11 part 4): its cases and their reference (GL-free, in
# sky_test_reference) and the GPU side that renders and compares them (sky_test_extremes: the
# engine and the reference together, for the GL test and sky-bench --extremes only).
add_library(sky_test_extremes STATIC extreme_table_run.cpp)
target_link_libraries(sky_test_extremes PUBLIC sky::engine sky_test_reference PRIVATE sky_warnings)
