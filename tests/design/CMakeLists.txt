# Sampling designs: the library (counts, bounds, reproducibility, maximin quality, spec
# errors) and the `isoquad design` command line.
add_executable(test_design
  star_design_test.cpp smolyak_grid_test.cpp latin_hypercube_test.cpp parameter_spec_test.cpp)
target_link_libraries(test_design PRIVATE isoquad_design GTest::gtest_main)
target_compile_definitions(test_design PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(test_design DISCOVERY_TIMEOUT 30)

set(spec9 ${CMAKE_SOURCE_DIR}/samples/t_shape/spec.csv)
set(spec6 ${CMAKE_SOURCE_DIR}/samples/casting/spec.csv)
add_test(NAME cli.design.star_37_for_9_parameters
  COMMAND $<TARGET_FILE:isoquad> design ${spec9} --method star -o ${ISOQUAD_TEST_OUT}/design_star9.csv)
set_tests_properties(cli.design.star_37_for_9_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "star design: 37 points, 9 parameters")
# The issue's acceptance line: a 65-point LHS beats the median of 100 random LHS (the test
# script compares the two printed numbers).
add_test(NAME cli.design.lhs65_beats_random_median
  COMMAND ${CMAKE_COMMAND} -DISOQUAD=$<TARGET_FILE:isoquad> -DSPEC=${spec6}
          -DOUT=${ISOQUAD_TEST_OUT}/design_lhs65.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/lhs_beats_random.cmake)
add_test(NAME cli.design.unknown_method_is_usage_error
  COMMAND $<TARGET_FILE:isoquad> design ${spec6} --method grid)
set_tests_properties(cli.design.unknown_method_is_usage_error PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown --method .grid.")
add_test(NAME cli.design.missing_spec_names_file
  COMMAND $<TARGET_FILE:isoquad> design ${ISOQUAD_TEST_OUT}/no_such_spec.csv --method star)
set_tests_properties(cli.design.missing_spec_names_file PROPERTIES
  PASS_REGULAR_EXPRESSION "no_such_spec.csv: cannot open")

# The committed design tables of the sample families are exactly what `isoquad design`
# writes today (so they are reproducible, and a change of algorithm shows up here).
set(regen ${CMAKE_CURRENT_SOURCE_DIR}/regenerates_committed.cmake)
foreach(row
    "t_shape:design:--method star"
    "t_shape:validation_design:--method lhs --points 4 --seed 101"
    "casting:design:--method lhs --points 65 --seed 1"
    "casting:validation_design:--method lhs --points 4 --seed 101"
    "plate:design:--method smolyak --level 2"
    "plate:validation_design:--method lhs --points 4 --seed 101")
  string(REPLACE ":" ";" entry "${row}")
  list(GET entry 0 fam)
  list(GET entry 1 table)
  list(GET entry 2 opts)
  set(spec ${CMAKE_SOURCE_DIR}/samples/${fam}/spec.csv)
  if(table STREQUAL "validation_design")
    set(spec ${CMAKE_SOURCE_DIR}/samples/${fam}/validation_spec.csv)
  endif()
  add_test(NAME cli.design.regenerates_${fam}_${table}
    COMMAND ${CMAKE_COMMAND} -DISOQUAD=$<TARGET_FILE:isoquad> -DSPEC=${spec} "-DOPTS=${opts}"
            -DCOMMITTED=${CMAKE_SOURCE_DIR}/samples/${fam}/${table}.csv
            -DOUT=${ISOQUAD_TEST_OUT}/regen_${fam}_${table}.csv -P ${regen})
endforeach()
