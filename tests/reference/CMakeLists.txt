# CPU reference validation. Fast cases run by default; tests/reference/slow/ carries label "slow"
# (ctest -L slow).
file(GLOB SKY_REF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sky_ref_tests ${SKY_REF_TESTS})
target_link_libraries(sky_ref_tests PRIVATE sky_ref sky_warnings GTest::gtest_main)
# The fast tier takes every case but the two that cost 20-35 s each (measured on 2 shared cores).
set(SKY_REF_NOT_FAST "OrdersVsPathTrace.*:MultipleScatteringBake.*")
gtest_discover_tests(sky_ref_tests TEST_FILTER "-${SKY_REF_NOT_FAST}" PROPERTIES LABELS "reference-fast" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(sky_ref_tests TEST_FILTER "${SKY_REF_NOT_FAST}" PROPERTIES LABELS "reference" DISCOVERY_TIMEOUT 60)

file(GLOB SKY_REF_SLOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow/*_test.cpp)
if(SKY_REF_SLOW_TESTS)
  add_executable(sky_ref_slow_tests ${SKY_REF_SLOW_TESTS})
  target_link_libraries(sky_ref_slow_tests PRIVATE sky_ref sky_warnings GTest::gtest_main)
  gtest_discover_tests(sky_ref_slow_tests PROPERTIES LABELS "slow" DISCOVERY_TIMEOUT 60)
endif()

# The strategy comparison tests take the cloud layer of a demo scene.
foreach(t sky_ref_tests sky_ref_slow_tests)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE SKY_DEMO_CLOUD_SCENE="${PROJECT_SOURCE_DIR}/demo/scenes/clouds.json")
  endif()
endforeach()

# sky-ref CLI: the atmosphere subcommands' help and their error messages (flag + allowed range).
function(sky_ref_cli_test name regex)
  add_test(NAME ${name} COMMAND $<TARGET_FILE:sky-ref> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "reference;cli;fast" PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
function(sky_ref_cli_fails name regex)
  # Must exit non-zero AND print the message: the regex is checked by a wrapper that also
  # asserts the status (WILL_FAIL alone would accept any failure).
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:sky-ref> -DREGEX=${regex}
           "-DARGS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "reference;cli;fast")
endfunction()
sky_ref_cli_test(cli_help_lists_subcommands "radiance.*irradiance.*slab.*lut.*image" --help)
sky_ref_cli_test(cli_radiance_help "--view-azimuth.*--queries.*--method" radiance --help)
sky_ref_cli_test(cli_irradiance_help "--sun-zenith.*--orders" irradiance --help)
sky_ref_cli_test(cli_radiance_single_scattering
  "wavelength_nm,radiance,std_error,transmittance\n680,[0-9.e-]+,0,0\\.88"
  radiance --sun-zenith 30 --view-zenith 60 --view-azimuth 90 --orders 1 --quiet)
sky_ref_cli_fails(cli_unknown_flag "unknown flag '--colour'" radiance --colour red)
sky_ref_cli_fails(cli_missing_value "--altitude needs a value" radiance --sun-zenith 10 --view-zenith 0 --altitude)
sky_ref_cli_fails(cli_zenith_range "--sun-zenith must be a number in \\[0, 180\\] \\(got 200\\)" radiance --sun-zenith 200 --view-zenith 0)
sky_ref_cli_fails(cli_view_zenith_range "--view-zenith must be a number in \\[0, 180\\]" radiance --sun-zenith 10 --view-zenith -5)
sky_ref_cli_fails(cli_unknown_preset "unknown preset 'venus' \\(allowed: clear-sky-2016, earth" radiance --preset venus --sun-zenith 10 --view-zenith 0)
sky_ref_cli_fails(cli_wavelength_range "--wavelengths.*allowed 360..830 nm" radiance --wavelengths 300,550 --sun-zenith 10 --view-zenith 0 --orders 1)
sky_ref_cli_fails(cli_orders_range "--orders must be an integer in \\[1, 1000\\] or all" radiance --orders 0 --sun-zenith 10 --view-zenith 0)
sky_ref_cli_fails(cli_method_choice "--method must be one of orders\\|pathtrace" radiance --method guess --sun-zenith 10 --view-zenith 0)
sky_ref_cli_fails(cli_negative_altitude "--altitude must be a number in \\[0, 1e\\+09\\]" irradiance --altitude -1 --sun-zenith 10)
sky_ref_cli_fails(cli_negative_coefficient "components\\[0\\].sigma_s must be in \\[0, 1\\] m\\^-1 \\(got -1e-06 at 680 nm\\)" radiance
  --atmosphere ${CMAKE_CURRENT_SOURCE_DIR}/data/negative_sigma.json --sun-zenith 10 --view-zenith 0 --orders 1)
sky_ref_cli_fails(cli_bad_g "components\\[0\\].phase.g must be in \\[-0.9999, 0.9999\\] \\(got 1.2\\)" radiance
  --atmosphere ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_g.json --sun-zenith 10 --view-zenith 0 --orders 1)
sky_ref_cli_fails(cli_unknown_subcommand "unknown subcommand 'paint'" paint)
sky_ref_cli_test(cli_radiance_queries_file
  "altitude,sun_zenith,view_zenith,view_azimuth,wavelength_nm,radiance,std_error,transmittance\n0,30,60,90,680,.*\n100000,60,100,30,440,"
  radiance --queries ${CMAKE_CURRENT_SOURCE_DIR}/data/two_queries.csv --orders 1 --quiet)
sky_ref_cli_fails(cli_queries_with_angles "--sun-zenith cannot be combined with --queries" radiance
  --queries ${CMAKE_CURRENT_SOURCE_DIR}/data/two_queries.csv --sun-zenith 10)
sky_ref_cli_test(cli_strategies_help "--scenes.*--strategies.*--max-seconds.*--plot-dir" strategies --help)
sky_ref_cli_test(cli_strategies_slab_smoke "scene,quantity,strategy,unbiased.*\nslab,radiance,analytic,1,0,4000,.*\nslab,transmittance,ratio-global,1,0,4000,"
  strategies --scenes slab --levels 1 --strategies analytic,ratio-global --quiet)
sky_ref_cli_fails(cli_strategies_unknown_scene "--scenes must be a comma-separated list of slab.earth-ground.* \\(got unknown name 'mars'\\)" strategies --scenes mars)
sky_ref_cli_fails(cli_strategies_empty_item "--strategies must be a comma-separated list of .* without empty items \\(got 'analytic,'\\)" strategies --strategies analytic,)
sky_ref_cli_fails(cli_strategies_levels_range "--levels must be an integer in \\[1, 8\\] \\(got 9\\)" strategies --levels 9)
sky_ref_cli_fails(cli_strategies_max_seconds_range "--max-seconds must be a number in \\[0.1, 100000\\]" strategies --max-seconds 0)
sky_ref_cli_fails(cli_strategies_out_extension "--out .*csv" strategies --scenes slab --out x.txt)
sky_ref_cli_fails(cli_strategies_cloud_scene_missing "--cloud-scene /nonexistent/clouds.json: " strategies --scenes cloud --cloud-scene /nonexistent/clouds.json)
sky_ref_cli_fails(cli_strategies_plot_needs_out "--plot-dir needs --out" strategies --scenes slab --plot-dir .)
