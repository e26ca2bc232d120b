# Fuzz harnesses (docs/robustness.md, "Fuzzing"): the scene reader, the atmosphere reader and the
# tools' flag parser. With SKY_FUZZ (clang, SKY_SANITIZE) they are libFuzzer executables; otherwise the same
# harnesses get a replay main. Either way ctest runs every input of the corpus once (seeds from
# demo/scenes and luts/atmospheres, and under corpus/ every input that once failed): label fast.
set(SKY_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(sky_fuzz_harness name)
  cmake_parse_arguments(F "" "SOURCE" "LIBS;CORPUS" ${ARGN})
  if(SKY_FUZZ)
    add_executable(${name} ${F_SOURCE})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${F_SOURCE} replay_main.cpp)
  endif()
  target_include_directories(${name} PRIVATE ${SKY_FUZZ_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS} sky_warnings)
  # -runs=0: libFuzzer runs the corpus once and stops; the replay main ignores flags.
  add_test(NAME fuzz.${name}.corpus COMMAND ${name} -runs=0 ${F_CORPUS})
  set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS "fast;fuzz" TIMEOUT 120)
endfunction()

sky_fuzz_harness(fuzz_scene SOURCE fuzz_scene.cpp LIBS sky_model
  CORPUS ${SKY_FUZZ_DIR}/corpus/scene ${PROJECT_SOURCE_DIR}/demo/scenes)
sky_fuzz_harness(fuzz_atmosphere SOURCE fuzz_atmosphere.cpp LIBS sky_model
  CORPUS ${SKY_FUZZ_DIR}/corpus/atmosphere ${PROJECT_SOURCE_DIR}/luts/atmospheres ${PROJECT_SOURCE_DIR}/tests/reference/data)
set(SKY_FUZZ_FLAG_LIBS sky_ref_tools)
if(TARGET sky_render_flags)
  list(APPEND SKY_FUZZ_FLAG_LIBS sky_render_flags)
endif()
sky_fuzz_harness(fuzz_flags SOURCE fuzz_flags.cpp LIBS ${SKY_FUZZ_FLAG_LIBS} CORPUS ${SKY_FUZZ_DIR}/corpus/flags)
if(TARGET sky_render_flags)
  target_compile_definitions(fuzz_flags PRIVATE SKY_FUZZ_RENDER_FLAGS=1)
endif()
