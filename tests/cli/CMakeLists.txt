# The exit-status contract of every tool (README "Exit status"): each bad-input case exits 2
# with one line naming the flag or the file and field, writes nothing; successes exit 0.
add_executable(sky_cli_contract_tests exit_contract_test.cpp)
target_link_libraries(sky_cli_contract_tests PRIVATE sky::engine sky_warnings GTest::gtest_main)
target_compile_definitions(sky_cli_contract_tests PRIVATE SKY_RENDER_EXE_PATH="$<TARGET_FILE:sky-render>"
  SKY_REF_EXE_PATH="$<TARGET_FILE:sky-ref>" SKY_DEMO_EXE_PATH="$<TARGET_FILE:sky-demo>"
  SKY_BENCH_EXE_PATH="$<TARGET_FILE:sky-bench>" SKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sky_cli_contract_tests sky-render sky-ref sky-demo sky-bench)
gtest_discover_tests(sky_cli_contract_tests PROPERTIES LABELS "fast;cli" DISCOVERY_TIMEOUT 60)

add_executable(sky_cli_tests cli_render_test.cpp)
target_link_libraries(sky_cli_tests PRIVATE sky::engine sky_warnings GTest::gtest_main)
target_compile_definitions(sky_cli_tests PRIVATE SKY_RENDER_EXE="$<TARGET_FILE:sky-render>")
gtest_discover_tests(sky_cli_tests PROPERTIES LABELS "cli;fast" DISCOVERY_TIMEOUT 60)

# sky-demo opens a real GLFW window under Xvfb, renders a few frames and writes a screenshot.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME demo.xvfb_screenshot
    COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDEMO=$<TARGET_FILE:sky-demo>
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/demo-smoke -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.cmake)
  set_tests_properties(demo.xvfb_screenshot PROPERTIES LABELS "cli;gl;fast" TIMEOUT 120)
endif()
