# Runs `isoquad design SPEC OPTS -o OUT` and fails unless OUT equals the COMMITTED table.
separate_arguments(opts UNIX_COMMAND "${OPTS}")
execute_process(COMMAND ${ISOQUAD} design ${SPEC} ${opts} -o ${OUT} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isoquad design exited ${rc}: ${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} differs from a fresh `isoquad design ${OPTS}` (${OUT})")
endif()
