# The model layer alone: atmosphere files and presets, spectral tables, colour matching, the scene
# field tables. Links sky::model only (a model test that needed a solver would be misplaced).
file(GLOB SKY_MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sky_model_tests ${SKY_MODEL_TESTS})
target_link_libraries(sky_model_tests PRIVATE sky_model sky_warnings GTest::gtest_main)
gtest_discover_tests(sky_model_tests PROPERTIES LABELS "model-fast" DISCOVERY_TIMEOUT 60)
# The colour reference (`sky-ref colour`), read from the source tree by channel_colour_test.cpp.
target_compile_definitions(sky_model_tests PRIVATE
  SKY_COLOUR_REFERENCE="${PROJECT_SOURCE_DIR}/tests/data/sky_colour_reference.csv")
