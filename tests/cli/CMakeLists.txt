# The exit-status contract of every tool (README "Exit status"): each bad-input case exits 2
# with one line naming the flag or the file and field, writes nothing; successes exit 0.
add_executable(sky_cli_contract_tests exit_contract_test.cpp)
target_link_libraries(sky_cli_contract_tests PRIVATE sky::engine sky_warnings GTest::gtest_main)
target_compile_definitions(sky_cli_contract_tests PRIVATE SKY_RENDER_EXE_PATH="$<TARGET_FILE:sky-render>"
  SKY_REF_EXE_PATH="$<TARGET_FILE:sky-ref>" SKY_DEMO_EXE_PATH="$<TARGET_FILE:sky-demo>"
  SKY_BENCH_EXE_PATH="$<TARGET_FILE:sky-bench>" SKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sky_cli_contract_tests sky-render sky-ref sky-demo sky-bench)
gtest_discover_tests(sky_cli_contract_tests PROPERTIES LABELS "fast-cli" DISCOVERY_TIMEOUT 60)

# SIGKILL at any moment: the old file or the new one, never a part; the next run cleans up.
add_executable(sky_cli_kill_tests kill_safety_test.cpp)
target_link_libraries(sky_cli_kill_tests PRIVATE sky::engine sky_warnings GTest::gtest_main)
target_compile_definitions(sky_cli_kill_tests PRIVATE SKY_RENDER_EXE_PATH="$<TARGET_FILE:sky-render>")
add_dependencies(sky_cli_kill_tests sky-render)
gtest_discover_tests(sky_cli_kill_tests PROPERTIES LABELS "cli-faults" TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Scene mutants through sky-render: exit 0 with finite pixels or exit 2 with one line.
add_executable(sky_cli_mutation_tests scene_mutation_cli_test.cpp)
target_include_directories(sky_cli_mutation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(sky_cli_mutation_tests PRIVATE sky::engine sky_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(sky_cli_mutation_tests PRIVATE SKY_RENDER_EXE_PATH="$<TARGET_FILE:sky-render>"
  SKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sky_cli_mutation_tests sky-render)
gtest_discover_tests(sky_cli_mutation_tests TEST_FILTER "*Sample*" PROPERTIES LABELS "cli-mutation"
  TIMEOUT 120 DISCOVERY_TIMEOUT 60)
gtest_discover_tests(sky_cli_mutation_tests TEST_FILTER "*Fifth*" PROPERTIES LABELS "slow-cli-mutation"
  TIMEOUT 3600 DISCOVERY_TIMEOUT 60)

add_executable(sky_cli_tests cli_render_test.cpp)
target_link_libraries(sky_cli_tests PRIVATE sky::engine sky_warnings GTest::gtest_main)
target_compile_definitions(sky_cli_tests PRIVATE SKY_RENDER_EXE="$<TARGET_FILE:sky-render>")
gtest_discover_tests(sky_cli_tests PROPERTIES LABELS "cli-fast" DISCOVERY_TIMEOUT 60)

# sky-demo opens a real GLFW window under Xvfb, renders a few frames and writes a screenshot.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME demo.xvfb_screenshot
    COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDEMO=$<TARGET_FILE:sky-demo>
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/demo-smoke -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.cmake)
  set_tests_properties(demo.xvfb_screenshot PROPERTIES LABELS "cli;gl;fast" TIMEOUT 120)
endif()
