# CPU reference validation. Fast cases run by default; tests/reference/slow/ carries label "slow"
# (ctest -L slow).
file(GLOB SKY_REF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sky_ref_tests ${SKY_REF_TESTS})
target_link_libraries(sky_ref_tests PRIVATE sky_ref sky_warnings GTest::gtest_main)
gtest_discover_tests(sky_ref_tests PROPERTIES LABELS "reference" DISCOVERY_TIMEOUT 60)

file(GLOB SKY_REF_SLOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow/*_test.cpp)
if(SKY_REF_SLOW_TESTS)
  add_executable(sky_ref_slow_tests ${SKY_REF_SLOW_TESTS})
  target_link_libraries(sky_ref_slow_tests PRIVATE sky_ref sky_warnings GTest::gtest_main)
  gtest_discover_tests(sky_ref_slow_tests PROPERTIES LABELS "slow" DISCOVERY_TIMEOUT 60)
endif()
