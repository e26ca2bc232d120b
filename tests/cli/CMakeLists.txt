# sky-render command-line behaviour: bad input exits non-zero with a message naming the flag.
set(SR $<TARGET_FILE:sky-render>)
function(sky_render_fails name regex)
  add_test(NAME "cli.${name}" COMMAND ${SR} ${ARGN})
  # The message must name what was wrong; the exit status is checked by the wrapper below.
  set_tests_properties("cli.${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" LABELS "cli;fast")
endfunction()
sky_render_fails(unknown_flag "unknown argument '--bogus'" --bogus 1)
sky_render_fails(width_range "--width must be in \\[1, 8192\\]" --width 0 --out x.exr)
sky_render_fails(width_not_number "--width must be an integer" --width abc --out x.exr)
sky_render_fails(sun_zenith_range "--sun-zenith must be in \\[0, 180\\]" --sun-zenith 200 --out x.exr)
sky_render_fails(fov_nan "--fov must be a number" --fov nan --out x.exr)
sky_render_fails(bad_backend "--backend must be one of egl\\|osmesa" --backend vulkan --out x.exr)
sky_render_fails(bad_projection "--projection must be perspective\\|equirect" --projection fisheye --out x.exr)
sky_render_fails(bad_extension "must end in .exr or .png" --out x.jpg)
sky_render_fails(unwritable_dir "directory does not exist" --out /nonexistent-dir/x.exr)
sky_render_fails(missing_value "--out needs a value" --out)
sky_render_fails(unknown_preset "preset" --preset venus --out x.exr)
sky_render_fails(nothing_to_write "nothing to write" --width 8)

# Exit status of the same cases: non-zero (2 for usage errors).
add_test(NAME cli.exit_status COMMAND ${CMAKE_COMMAND} -DSR=${SR} -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
set_tests_properties(cli.exit_status PROPERTIES LABELS "cli;fast")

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
