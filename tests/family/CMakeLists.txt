# builder/family: params.csv parsing and the family consistency check on generated meshes.
add_executable(test_family params_csv_test.cpp family_check_test.cpp)
target_link_libraries(test_family PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_family DISCOVERY_TIMEOUT 30)
include(${CMAKE_CURRENT_SOURCE_DIR}/build_tshape.cmake)  # isoquad build/mesh on the coarse T-shape (decompose developer)

# The Slurm route (isoquad plan + a job array) on a single-node cluster that the test starts
# (munged, slurmctld, slurmd as background processes; scripts/setup-debian.sh installs them):
# the same quads and ROM as family.build.tshape_coarse. Label slurm: `ctest -LE slurm` leaves
# it out where Slurm cannot run (not root); it reports skipped (77) when not root.
add_executable(rom_same_model rom_same_model.cpp)
target_link_libraries(rom_same_model PRIVATE isoquad_rom)
add_test(NAME family.slurm.tshape_route
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_route.sh $<TARGET_FILE:isoquad> ${tshape}/params.csv
          ${built} ${built}/tshape.iqrom ${ISOQUAD_TEST_OUT}/family_slurm_tshape $<TARGET_FILE:rom_same_model>)
set_tests_properties(family.slurm.tshape_route PROPERTIES FIXTURES_REQUIRED "sample_t_shape;family_tshape_built"
  LABELS "slurm;nosan" TIMEOUT 1200 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
