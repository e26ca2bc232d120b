find_package(GTest REQUIRED)
include(GoogleTest)
# Tiers are ctest labels: fast (every change), slow (hours); the default suite is -LE slow.
# gtest_discover_tests splits a label list into separate arguments ("a;b" gives the label a and
# drops b), so discovered tests carry one label whose parts are joined by '-' ("model-fast"):
# ctest -L takes a regular expression, so -L fast and -L model both select it.
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(fuzz)
if(SKY_BUILD_GL)
  add_subdirectory(engine)
  add_subdirectory(support)
  add_subdirectory(gl)
  add_subdirectory(cli)
  add_subdirectory(bench)
  add_subdirectory(golden)
endif()

# The layer rules: include lines of every source and the targets' link libraries.
add_test(NAME layers.includes_and_links COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
  "-DENGINE_LINKS=$<JOIN:$<$<TARGET_EXISTS:sky_engine>:$<TARGET_PROPERTY:sky_engine,LINK_LIBRARIES>>,|>"
  "-DMODEL_LINKS=$<JOIN:$<TARGET_PROPERTY:sky_model,LINK_LIBRARIES>,|>"
  "-DREF_LINKS=$<JOIN:$<TARGET_PROPERTY:sky_ref,LINK_LIBRARIES>,|>"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
set_tests_properties(layers.includes_and_links PROPERTIES LABELS "fast;layers")

# The installed package, moved, builds and runs the host example with the trees out of reach.
if(SKY_BUILD_GL)
  add_test(NAME install.relocated_host_example
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
            -DCMAKE_GENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
  set_tests_properties(install.relocated_host_example PROPERTIES LABELS "install" TIMEOUT 900)
endif()
