# Runs `isoquad design --method lhs --points 65 --compare-random 100` and fails unless the
# design's minimum distance is larger than the random median and the CSV has 65 rows.
execute_process(COMMAND ${ISOQUAD} design ${SPEC} --method lhs --points 65 --seed 1
                        --compare-random 100 -o ${OUT}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isoquad design exited ${rc}")
endif()
string(REGEX MATCH "min pairwise distance \\(normalised[^:]*: ([0-9.]+)" _ "${out}")
set(design_min ${CMAKE_MATCH_1})
string(REGEX MATCH "median min pairwise distance of 100 random LHS: ([0-9.]+)" _ "${out}")
set(random_median ${CMAKE_MATCH_1})
if(design_min STREQUAL "" OR random_median STREQUAL "")
  message(FATAL_ERROR "distances not printed")
endif()
if(NOT design_min GREATER random_median)
  message(FATAL_ERROR "maximin LHS ${design_min} does not beat random median ${random_median}")
endif()
file(STRINGS ${OUT} rows)
list(LENGTH rows n)
if(NOT n EQUAL 66)
  message(FATAL_ERROR "expected header + 65 rows, got ${n} lines")
endif()
