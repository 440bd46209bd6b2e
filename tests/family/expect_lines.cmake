# cmake -DCMD="prog;arg;..." -DCODE=N -DLINES="regex;regex;..." [-DABSENT=path] -P expect_lines.cmake
# Runs CMD; fails unless it exits with CODE, its stdout+stderr matches every regex of LINES
# (each on its own, anywhere in the output) and, if given, ABSENT does not exist afterwards.
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL CODE)
  message(FATAL_ERROR "exit code ${rc}, expected ${CODE}\n--- output:\n${out}")
endif()
foreach(re IN LISTS LINES)
  if(NOT out MATCHES "${re}")
    message(FATAL_ERROR "output does not match /${re}/\n--- output:\n${out}")
  endif()
endforeach()
if(DEFINED ABSENT AND EXISTS "${ABSENT}")
  message(FATAL_ERROR "${ABSENT} exists: something was written")
endif()
