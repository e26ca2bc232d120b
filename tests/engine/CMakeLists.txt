# The engine's GL-free parts (closed forms, planning, view maths) against the reference: no
# context, one process.
file(GLOB SKY_ENGINE_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sky_engine_unit_tests ${SKY_ENGINE_UNIT_TESTS})
target_include_directories(sky_engine_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(sky_engine_unit_tests PRIVATE sky::engine sky_ref sky_glad sky_warnings GTest::gtest_main)
gtest_discover_tests(sky_engine_unit_tests PROPERTIES LABELS "engine-fast" DISCOVERY_TIMEOUT 60)
