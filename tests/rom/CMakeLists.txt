# ROM builder tests: analytic quad families generated in code (rom_test_families.h).
add_executable(rom_tests
  quad_mesh_io_test.cpp rom_inputs_test.cpp pod_test.cpp interpolation_test.cpp rom_test.cpp
  shared_kriging_test.cpp)
target_link_libraries(rom_tests PRIVATE isoquad_rom GTest::gtest_main)
target_compile_definitions(rom_tests PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(rom_tests DISCOVERY_TIMEOUT 30)

add_executable(rom_slow_tests loo_rebuild_test.cpp)
target_link_libraries(rom_slow_tests PRIVATE isoquad_rom GTest::gtest_main)
gtest_discover_tests(rom_slow_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS nosan)

# The runtime evaluating the builder's files (the two sides of the schema).
if(TARGET isoquad_runtime_static)
  add_executable(rom_runtime_tests runtime_match_test.cpp)
  target_link_libraries(rom_runtime_tests PRIVATE isoquad_rom isoquad_runtime_static GTest::gtest_main)
  target_compile_definitions(rom_runtime_tests PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
  gtest_discover_tests(rom_runtime_tests DISCOVERY_TIMEOUT 30)
endif()

# CLI: fixtures written by rom_make_family, then `isoquad rom` on them.
add_executable(rom_make_family make_family.cpp)
target_link_libraries(rom_make_family PRIVATE isoquad_rom)
set(ROM_FIX ${ISOQUAD_TEST_OUT}/rom_cli)
file(MAKE_DIRECTORY ${ROM_FIX})
add_test(NAME rom_cli_fixtures COMMAND rom_make_family ${ROM_FIX})
set_tests_properties(rom_cli_fixtures PROPERTIES FIXTURES_SETUP rom_cli)
# the shared helper of tests/cli: exit code + output regex
set(EXPECT sh ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(ISOQUAD $<TARGET_FILE:isoquad>)
function(rom_cli_test name code regex)
  add_test(NAME rom_cli_${name} COMMAND ${EXPECT} ${code} ${regex} ${ISOQUAD} rom ${ARGN})
  set_tests_properties(rom_cli_${name} PROPERTIES FIXTURES_REQUIRED rom_cli)
endfunction()
rom_cli_test(build_validate 0 "validation on 10 held-out instances: RMS"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/train.iqrom --validate ${ROM_FIX}/test.csv --modes 8 --quiet --unit mm)
set_tests_properties(rom_cli_build_validate PROPERTIES FIXTURES_SETUP rom_cli_train)
# Units from the table's `height[mm]` header cells into the file, read back through the runtime.
add_test(NAME rom_cli_units_round_trip COMMAND ${ISOQUAD} info ${ROM_FIX}/train.iqrom)
set_tests_properties(rom_cli_units_round_trip PROPERTIES FIXTURES_REQUIRED "rom_cli;rom_cli_train"
  PASS_REGULAR_EXPRESSION "height +\\[mm\\] +min 0\\.[0-9]+.*position +\\[mm\\].*stretch +\\[\\] +min")
rom_cli_test(validate_unit_clash 1 "test_cm.csv: column 'height' is in cm, the ROM's parameter in mm"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/x.iqrom --validate ${ROM_FIX}/test_cm.csv --interp rbf --modes 3 --quiet)
rom_cli_test(json 0 "\"loo_rms_length\":[0-9.e-]+.*\"validation\":[{]\"count\":10"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/train_json.iqrom --validate ${ROM_FIX}/test.csv --json --kernel matern52 --nugget auto)
rom_cli_test(rbf_periodic 0 "interpolation: rbf, kernel mq"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/rbf.iqrom --interp rbf --kernel mq --periodic position=1 --energy 0.999 --quiet)
rom_cli_test(exact_cylinder 0 "leave-one-out vertex error: RMS [0-9.]+e-1[0-9]"
  ${ROM_FIX}/cyl.csv -o ${ROM_FIX}/cyl.iqrom --quiet --pod svd)
rom_cli_test(bad_connectivity 1 "instance 3 .*bad_3.ply.* quad 3 is"
  ${ROM_FIX}/bad.csv -o ${ROM_FIX}/bad.iqrom --quiet)
rom_cli_test(missing_csv 1 "nope.csv: cannot open" ${ROM_FIX}/nope.csv -o ${ROM_FIX}/x.iqrom)
rom_cli_test(unknown_option 2 "unknown option --frobnicate" ${ROM_FIX}/train.csv -o x.iqrom --frobnicate)
rom_cli_test(modes_and_energy 2 "--modes or --energy, not both" ${ROM_FIX}/train.csv -o x.iqrom --modes 3 --energy 0.9)
rom_cli_test(linear_periodic 2 "linear is not periodic"
  ${ROM_FIX}/train.csv -o x.iqrom --periodic position=1 --trend linear)
rom_cli_test(unknown_periodic 1 "periodic parameter 'phase' is not a column"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/x.iqrom --periodic phase=100 --quiet)
rom_cli_test(help 0 "--validate CSV" --help)
rom_cli_test(shared_hyperparameters 0 "leave-one-out vertex error: RMS"
  ${ROM_FIX}/train.csv -o ${ROM_FIX}/shared.iqrom --hyperparameters shared --modes 8 --quiet)
rom_cli_test(bad_hyperparameters 2 "--hyperparameters must be auto, shared or per-mode"
  ${ROM_FIX}/train.csv -o x.iqrom --hyperparameters joint)

# Held-out error of our kriging vs POD + scikit-learn GaussianProcessRegressor (anisotropic
# RBF) on the same snapshots and modes (Debian's sklearn needs /usr/bin/python3).
add_test(NAME rom_kriging_vs_sklearn
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_sklearn.py ${ISOQUAD}
          ${CMAKE_SOURCE_DIR}/scripts/sklearn_baseline.py ${ROM_FIX})
set_tests_properties(rom_kriging_vs_sklearn PROPERTIES FIXTURES_REQUIRED rom_cli LABELS nosan)
