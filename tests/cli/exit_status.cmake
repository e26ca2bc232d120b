# Every bad-input case must exit non-zero and must not leave an output file behind.
set(cases
  "--bogus|1"
  "--width|0|--out|x.exr"
  "--sun-zenith|200|--out|x.exr"
  "--backend|vulkan|--out|x.exr"
  "--out|/nonexistent-dir/x.exr"
  "--preset|venus|--out|cli-exit-status.exr")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" args "${c}")
  execute_process(COMMAND ${SR} ${args} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    message(FATAL_ERROR "sky-render ${args} exited 0")
  endif()
endforeach()
if(EXISTS cli-exit-status.exr)
  message(FATAL_ERROR "a failed run left cli-exit-status.exr behind")
endif()
