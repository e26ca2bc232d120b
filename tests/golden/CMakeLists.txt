# The golden-image suite: sky-golden renders each case of golden.json on EGL and on OSMesa and
# compares it with its reviewed golden (images/<backend>/), one ctest per backend and case; the
# mutation test proves the comparison flags a perturbed input; the sensitivity search (slow)
# reports the smallest perturbation each case detects.
find_package(OpenImageIO CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_executable(sky-golden sky_golden.cpp golden_set.cpp golden_render.cpp golden_compare.cpp
  golden_reference.cpp golden_mutation.cpp)
target_link_libraries(sky-golden PRIVATE sky::engine sky_glad sky_ref sky_test_reference OpenImageIO::OpenImageIO
  CLI11::CLI11 nlohmann_json::nlohmann_json sky_warnings)

set(SKY_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SKY_GOLDEN_DIR}/golden.json)
file(READ ${SKY_GOLDEN_DIR}/golden.json SKY_GOLDEN_JSON)
string(JSON SKY_GOLDEN_COUNT LENGTH "${SKY_GOLDEN_JSON}" scenes)
math(EXPR SKY_GOLDEN_LAST "${SKY_GOLDEN_COUNT} - 1")
foreach(backend egl osmesa)
  foreach(i RANGE ${SKY_GOLDEN_LAST})
    string(JSON scene GET "${SKY_GOLDEN_JSON}" scenes ${i} name)
    add_test(NAME golden.${backend}.${scene}
      COMMAND sky-golden check --set ${SKY_GOLDEN_DIR} --backend ${backend} --scene ${scene}
              --artifacts ${CMAKE_BINARY_DIR}/golden-failures)
    set_tests_properties(golden.${backend}.${scene} PROPERTIES LABELS "fast;golden" TIMEOUT 300)
  endforeach()
endforeach()
# Both backends are llvmpipe here and render the same bits; the mutations run on one, in the
# default suite on six cases that take every perturbation (the sky, the clouds from outside and
# inside, twilight, orbit, the host composite: 42 s in a clean CI run; all 15 took 5.6 min at load 10); the
# sensitivity search (slow) runs all 15 and reports the smallest amount each detects.
add_test(NAME golden.mutations COMMAND sky-golden mutations --set ${SKY_GOLDEN_DIR} --backend egl
  --scene sky_default --scene clouds_fragment --scene inside_cloud --scene twilight_deep --scene orbit
  --scene host_composite)
set_tests_properties(golden.mutations PROPERTIES LABELS "golden" TIMEOUT 1200)
add_test(NAME golden.sensitivity COMMAND sky-golden sensitivity --set ${SKY_GOLDEN_DIR} --backend egl
  --out ${CMAKE_BINARY_DIR}/golden-sensitivity.json)
set_tests_properties(golden.sensitivity PROPERTIES LABELS "slow;golden" TIMEOUT 7200)
