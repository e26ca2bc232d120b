file(REMOVE ${PREFIX}.exr ${PREFIX}.png ${PREFIX}-window.png)
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 640x360x24" ${DEMO} --width 320 --height 180
                        --frames 3 --screenshot ${PREFIX}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sky-demo exited ${rc}")
endif()
foreach(f ${PREFIX}.exr ${PREFIX}.png ${PREFIX}-window.png)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "sky-demo did not write ${f}")
  endif()
endforeach()
