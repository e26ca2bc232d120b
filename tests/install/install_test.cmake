# The package is relocatable and complete: `cmake --install` into a temporary prefix, the prefix
# moved elsewhere, no path of the source or build tree inside it; then, with the source and build
# trees hidden (a private mount namespace with empty tmpfs over both, where unshare allows it),
# the host example (demo/host_example, copied out) is configured and built against the moved
# package alone with find_package(sky 0.2 CONFIG REQUIRED), renders a frame offscreen with --check
# (its GL state must survive the engine's frame), and the installed sky-render renders a scene.
# cmake -DSOURCE=<source dir> -DBUILD=<build dir> -DCMAKE_GENERATOR=Ninja -P install_test.cmake
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

execute_process(COMMAND mktemp -d /tmp/sky-install-test.XXXXXX OUTPUT_VARIABLE tmp OUTPUT_STRIP_TRAILING_WHITESPACE)
set(stage ${tmp}/stage)
set(moved ${tmp}/moved/prefix)

run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${stage})
file(MAKE_DIRECTORY ${tmp}/moved)
file(RENAME ${stage} ${moved})
message(STATUS "installed and moved to ${moved}")

# No path of the trees in the package (libraries, CMake files, tools).
file(GLOB_RECURSE package_files ${moved}/lib/* ${moved}/bin/*)
foreach(f ${package_files})
  file(STRINGS ${f} hits REGEX "${SOURCE}|${BUILD}" LIMIT_COUNT 1)
  if(hits)
    message(FATAL_ERROR "${f} names the source or build tree: ${hits}")
  endif()
endforeach()
foreach(needed lib/cmake/sky/skyConfig.cmake lib/cmake/sky/skyConfigVersion.cmake lib/libsky_engine.a
        lib/libsky_model.a lib/libsky_ref.a include/sky/renderer.h include/sky/scene.h include/sky/model/atmosphere.h
        include/sky/reference/path_tracer.h share/sky/shaders/atmosphere/sky.frag share/sky/data/astm_g173.txt
        share/sky/atmospheres/earth.json bin/sky-render bin/sky-ref)
  if(NOT EXISTS ${moved}/${needed})
    message(FATAL_ERROR "the package has no ${needed}")
  endif()
endforeach()

# The host example, out of the source tree, against the moved package only.
file(COPY ${SOURCE}/demo/host_example/ DESTINATION ${tmp}/host_src)
run(${CMAKE_COMMAND} -S ${tmp}/host_src -B ${tmp}/host_build -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${moved})
run(${CMAKE_COMMAND} --build ${tmp}/host_build)

# Run with the trees out of reach where a private mount namespace is allowed.
set(commands "${tmp}/host_build/sky-host-example --out ${tmp}/host.png --exr ${tmp}/host.exr --check && \
${moved}/bin/sky-render --width 32 --height 16 --out ${tmp}/render.exr")
execute_process(COMMAND unshare -m true RESULT_VARIABLE can_unshare OUTPUT_QUIET ERROR_QUIET)
if(can_unshare EQUAL 0)
  run(unshare -m sh -c "mount -t tmpfs none ${BUILD} && mount -t tmpfs none ${SOURCE} && ${commands}")
  message(STATUS "ran with ${SOURCE} and ${BUILD} hidden:\n${last_output}")
else()
  run(sh -c "${commands}")
  message(STATUS "no private mount namespace here (unshare -m refused): ran with the trees in place, the package moved:\n${last_output}")
endif()
foreach(out host.png host.exr render.exr)
  if(NOT EXISTS ${tmp}/${out})
    message(FATAL_ERROR "nothing written: ${out}")
  endif()
endforeach()
file(REMOVE_RECURSE ${tmp})
